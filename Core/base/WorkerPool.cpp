#include "base/WorkerPool.h"

#include <algorithm>

namespace pillow
{

WorkerPool::WorkerPool(int threads)
{
  const int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  for (int w = 1; w < n; ++w)
    threads_.emplace_back([this, w] { serve(w); });
}

WorkerPool::~WorkerPool()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_)
    t.join();
}

bool WorkerPool::claim(std::uint32_t generation, int count, int& i)
{
  std::uint64_t v = next_.load();
  for (;;)
  {
    if (static_cast<std::uint32_t>(v >> 32) != generation || static_cast<int>(v & 0xffffffffu) >= count)
      return false;
    if (next_.compare_exchange_weak(v, v + 1))
    {
      i = static_cast<int>(v & 0xffffffffu);
      return true;
    }
  }
}

void WorkerPool::work(int worker, std::uint32_t generation, int count,
  const std::function<void(int, int)>& f)
{
  for (int i = 0; claim(generation, count, i);)
  {
    f(worker, i);
    if (finished_.fetch_add(1) + 1 == count)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

void WorkerPool::serve(int worker)
{
  std::uint32_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;)
  {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_)
      return;
    seen = generation_;
    const auto* job = job_;
    const int count = count_;
    lock.unlock();
    work(worker, seen, count, *job);
    lock.lock();
  }
}

void WorkerPool::run(int n, const std::function<void(int worker, int i)>& f)
{
  if (threads_.empty() || n < 2)
  {
    for (int i = 0; i < n; ++i)
      f(0, i);
    return;
  }
  std::uint32_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation = ++generation_;
    job_ = &f;
    count_ = n;
    finished_ = 0;
    next_ = static_cast<std::uint64_t>(generation) << 32;
  }
  wake_.notify_all();
  work(0, generation, n, f);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return finished_.load() == n; });
}

} // namespace pillow
