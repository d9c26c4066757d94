#include "slopenav/common/task_team.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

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
