// Tasks that depend on earlier ones, run side by side where they do not: each task starts once
// the earlier tasks it names are done, a free worker taking the lowest task that is ready. When
// each task names every earlier task whose results it reads or whose inputs it writes, the
// results are those of running the tasks one by one in order, whatever the schedule.
#pragma once

#include "base/WorkerPool.h"

#include <functional>
#include <vector>

namespace pillow
{

/// f(worker, t) for every task t < after.size(), each after the tasks of after[t] (all lower
/// than t; std::invalid_argument otherwise). An exception of f ends its task only; the one of
/// the lowest task that threw is rethrown once all have run. With one worker: in order.
void runDependentTasks(WorkerPool& pool, const std::vector<std::vector<int>>& after,
  const std::function<void(int worker, int task)>& f);

} // namespace pillow
