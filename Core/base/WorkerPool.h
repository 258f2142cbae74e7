// A fixed set of threads for loops of independent iterations: run(n, f) calls f(worker, i) for
// every i < n and returns when all are done. Each iteration writes its own result slot, so the
// outcome does not depend on the schedule or on the number of threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pillow
{

class WorkerPool
{
public:
  /// threads: workers including the calling one; 0 = std::thread::hardware_concurrency().
  explicit WorkerPool(int threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }
  /// f(worker, i) for i in [0, n), worker in [0, size()); the caller works as worker 0.
  void run(int n, const std::function<void(int worker, int i)>& f);

private:
  bool claim(std::uint32_t generation, int count, int& i);
  void work(int worker, std::uint32_t generation, int count, const std::function<void(int, int)>& f);
  void serve(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* job_ = nullptr; // under mutex_
  int count_ = 0;                                      // iterations of the job, under mutex_
  std::uint32_t generation_ = 0;                       // job number, under mutex_
  // (generation << 32) | next iteration: a thread that wakes late cannot take an iteration of
  // a later job with the data of an earlier one.
  std::atomic<std::uint64_t> next_{ 0 };
  std::atomic<int> finished_{ 0 }; // iterations of the current job done
  bool stop_ = false;
};

} // namespace pillow
