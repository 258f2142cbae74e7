// runDependentTasks: every task starts after the earlier tasks it names, independent ones run
// side by side, one worker runs them in order, and a failing task does not stop the others.
#include "base/DependentTasks.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

using namespace pillow;

namespace
{
// Task t waits for t - 1 when t is a multiple of 3 and for t - 4 when t is even.
std::vector<std::vector<int>> chains(int n)
{
  std::vector<std::vector<int>> after(n);
  for (int t = 0; t < n; ++t)
  {
    if (t % 3 == 0 && t >= 1)
      after[t].push_back(t - 1);
    if (t % 2 == 0 && t >= 4)
      after[t].push_back(t - 4);
  }
  return after;
}
} // namespace

TEST(DependentTasks, EachTaskStartsAfterTheTasksItNames)
{
  const auto after = chains(40);
  WorkerPool pool(2);
  std::atomic<int> clock{ 0 };
  std::vector<int> start(40, -1), end(40, -1);
  std::vector<double> value(40, 0.0); // t plus the values it waits for: the in-order result
  runDependentTasks(pool, after, [&](int, int t) {
    start[t] = clock++;
    double v = t;
    for (int a : after[t])
      v += value[a];
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    value[t] = v;
    end[t] = clock++;
  });
  std::vector<double> inOrder(40, 0.0);
  for (int t = 0; t < 40; ++t)
  {
    inOrder[t] = t;
    for (int a : after[t])
    {
      EXPECT_LT(end[a], start[t]) << a << " before " << t;
      inOrder[t] += inOrder[a];
    }
  }
  EXPECT_EQ(value, inOrder);
}

TEST(DependentTasks, IndependentTasksRunSideBySide)
{
  WorkerPool pool(2);
  std::atomic<int> running{ 0 }, most{ 0 };
  runDependentTasks(pool, std::vector<std::vector<int>>(12), [&](int, int) {
    const int now = ++running;
    for (int m = most.load(); now > m && !most.compare_exchange_weak(m, now);)
      ;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    --running;
  });
  EXPECT_EQ(most.load(), 2);
}

TEST(DependentTasks, OneWorkerRunsThemInOrder)
{
  WorkerPool pool(1);
  std::vector<int> order;
  runDependentTasks(pool, chains(17), [&](int worker, int t) {
    EXPECT_EQ(worker, 0);
    order.push_back(t);
  });
  ASSERT_EQ(order.size(), 17u);
  for (int t = 0; t < 17; ++t)
    EXPECT_EQ(order[t], t);
}

TEST(DependentTasks, AFailureEndsItsTaskOnlyAndTheLowestIsRethrown)
{
  WorkerPool pool(2);
  std::mutex m;
  std::vector<int> ran;
  try
  {
    runDependentTasks(pool, chains(20), [&](int, int t) {
      {
        std::lock_guard<std::mutex> lock(m);
        ran.push_back(t);
      }
      if (t == 7 || t == 12)
        throw std::runtime_error("task " + std::to_string(t));
    });
    FAIL() << "no exception";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "task 7");
  }
  EXPECT_EQ(ran.size(), 20u);
}

TEST(DependentTasks, RejectsWaitingForALaterTask)
{
  WorkerPool pool(2);
  EXPECT_THROW(runDependentTasks(pool, { {}, { 1 } }, [](int, int) {}), std::invalid_argument);
  EXPECT_THROW(runDependentTasks(pool, { { 1 }, {} }, [](int, int) {}), std::invalid_argument);
}
