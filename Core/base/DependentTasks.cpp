#include "base/DependentTasks.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>

namespace pillow
{

void runDependentTasks(WorkerPool& pool, const std::vector<std::vector<int>>& after,
  const std::function<void(int worker, int task)>& f)
{
  const int n = static_cast<int>(after.size());
  std::vector<int> waiting(n, 0);        // per task, how many of after[t] are not done
  std::vector<std::vector<int>> unblocks(n); // per task, the tasks waiting for it
  std::set<int> ready;                   // not started, nothing to wait for
  for (int t = 0; t < n; ++t)
  {
    for (int a : after[t])
    {
      if (a < 0 || a >= t)
        throw std::invalid_argument("runDependentTasks: a task can wait for earlier tasks only");
      unblocks[a].push_back(t);
      ++waiting[t];
    }
    if (waiting[t] == 0)
      ready.insert(t);
  }
  std::vector<std::exception_ptr> errors(n);
  std::mutex mutex;
  std::condition_variable changed;
  int started = 0;
  pool.run(pool.size(), [&](int worker, int) {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;)
    {
      // Nothing ready while tasks are left: one is running (the lowest unfinished task waits
      // for nothing), and its end wakes us.
      changed.wait(lock, [&] { return !ready.empty() || started == n; });
      if (ready.empty())
        return;
      const int t = *ready.begin();
      ready.erase(ready.begin());
      ++started;
      lock.unlock();
      try
      {
        f(worker, t);
      }
      catch (...)
      {
        errors[t] = std::current_exception();
      }
      lock.lock();
      for (int s : unblocks[t])
        if (--waiting[s] == 0)
          ready.insert(s);
      changed.notify_all();
    }
  });
  for (const std::exception_ptr& e : errors)
    if (e)
      std::rethrow_exception(e);
}

} // namespace pillow
