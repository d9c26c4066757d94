#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "slopenav/common/task_team.hpp"

#if defined(__linux__)
#include <sched.h>
#endif

using slopenav::TaskTeam;

TEST(TaskTeam, EveryPartRunsOncePerRun) {
  TaskTeam team(3);
  ASSERT_EQ(team.size(), 3);
  std::vector<std::atomic<int>> calls(3);
  for (int run = 1; run <= 1000; ++run) {
    team.run([&](int k) { ++calls[static_cast<std::size_t>(k)]; });
    for (const auto& c : calls) ASSERT_EQ(c.load(), run);
  }
}

TEST(TaskTeam, ThePartsRunOnTheTeamsThreads) {
  // A part that takes a while leaves the other to another member.
  TaskTeam team(2);
  std::set<std::thread::id> ids;
  for (int run = 0; run < 20 && ids.size() < 2; ++run) {
    std::vector<std::thread::id> by_part(2);
    team.run([&](int k) {
      by_part[static_cast<std::size_t>(k)] = std::this_thread::get_id();
      if (k == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    ids.insert(by_part.begin(), by_part.end());
  }
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_TRUE(ids.contains(std::this_thread::get_id()));
}

TEST(TaskTeam, RunReturnsOnlyWhenEveryPartIsDone) {
  // Each run's results are read right after it: a run that returned early would lose counts.
  TaskTeam team(2);
  std::vector<long> sums(2, 0);
  long expected = 0;
  for (int run = 0; run < 20'000; ++run) {
    team.run([&](int k) { sums[static_cast<std::size_t>(k)] += run + k; });
    expected += run;
    ASSERT_EQ(sums[0], expected);
    ASSERT_EQ(sums[1], expected + run + 1);
  }
}

TEST(TaskTeam, AnIdleTeamWakesUpForTheNextRun) {
  TaskTeam team(2);
  std::atomic<int> calls{0};
  for (int run = 0; run < 3; ++run) {
    // Long enough for the waiting member to stop spinning and block.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    team.run([&](int) { ++calls; });
  }
  EXPECT_EQ(calls.load(), 6);
}

TEST(TaskTeam, AHelperWokenWhileTheCallerWorksRunsOnAnotherCpu) {
#if defined(__linux__)
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof(allowed), &allowed), 0);
  if (CPU_COUNT(&allowed) < 2) GTEST_SKIP() << "the process may use one CPU only";
  TaskTeam team(2);
  int helper_parts = 0;
  for (int run = 0; run < 10; ++run) {
    // Long enough for the helper to stop spinning and block: the run must wake it.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int callers_cpu = -1, helpers_cpu = -1;
    std::thread::id helper;
    std::atomic<bool> second_started{false};
    team.run([&](int k) {
      if (k == 0) {
        callers_cpu = sched_getcpu();
        // The caller keeps its CPU busy for a while (but never waits for the other part
        // unboundedly: the caller may have to run it itself).
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(30);
        while (!second_started.load() && std::chrono::steady_clock::now() < until) {
        }
      } else {
        second_started.store(true);
        helpers_cpu = sched_getcpu();
        helper = std::this_thread::get_id();
      }
    });
    if (helper == std::this_thread::get_id()) continue;  // the caller ran both parts
    ++helper_parts;
    EXPECT_NE(helpers_cpu, callers_cpu) << "run " << run;
  }
  EXPECT_GT(helper_parts, 0);
#else
  GTEST_SKIP() << "CPU placement is only managed on Linux";
#endif
}

TEST(TaskTeam, TheLowestPartsExceptionIsRethrownAndTheTeamStaysUsable) {
  TaskTeam team(3);
  try {
    team.run([](int k) {
      if (k >= 1) throw std::runtime_error("part " + std::to_string(k));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "part 1");
  }
  std::atomic<int> calls{0};
  team.run([&](int) { ++calls; });
  EXPECT_EQ(calls.load(), 3);
}

TEST(TaskTeam, ATeamOfOneRunsOnTheCaller) {
  TaskTeam team(1);
  std::thread::id id;
  team.run([&](int k) {
    EXPECT_EQ(k, 0);
    id = std::this_thread::get_id();
  });
  EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(TaskTeam, BadSizesAreRejected) {
  EXPECT_THROW(TaskTeam{0}, std::invalid_argument);
  EXPECT_THROW(TaskTeam{TaskTeam::kMaxMembers + 1}, std::invalid_argument);
}
