#pragma once
// A fixed team of threads that runs the parts 0 .. size() - 1 of a task at once and waits for
// all of them (fork-join), for the stages of a computation that split into independent parts.
//
// Each part runs exactly once per run, on whichever member claims it first: every member first
// claims the part of its own index (so that, on an idle machine, a part stays on the same core
// from run to run and keeps its cache), then any part left. The calling thread is member 0. A
// member that the operating system has not scheduled in time therefore never holds a run up:
// the others do its part, and a run on a busy machine costs about what one thread would.
// Between runs the members spin for a few tens of microseconds (the next stage of a computation
// usually follows at once) and then block, so an idle team costs no CPU.
//
// The helpers are kept off the CPU the caller runs on (Linux; when the process may use more than
// one CPU): woken while the caller works, a helper the scheduler puts on the caller's own CPU waits
// there until the caller's time slice ends, milliseconds later. That happens where an idle CPU does
// not count as idle to the scheduler, as on virtual machines whose idle virtual CPUs are reported
// preempted: there, a team of two woken at the start of each 30 Hz frame was slower than one thread.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace slopenav {

class TaskTeam {
 public:
  static constexpr int kMaxMembers = 64;

  /// A team of `members` in [1, kMaxMembers] (members - 1 threads are started); throws
  /// std::invalid_argument otherwise.
  explicit TaskTeam(int members);
  ~TaskTeam();
  TaskTeam(const TaskTeam&) = delete;
  TaskTeam& operator=(const TaskTeam&) = delete;

  int size() const { return static_cast<int>(errors_.size()); }

  /// Calls task(k) once for every part k in [0, size()), on up to size() threads at once, and
  /// returns when every call has returned. Parts must not wait for each other (they may run one
  /// after the other on the calling thread). If calls threw, the exception of the lowest part is
  /// rethrown then. One run at a time: not to be called from two threads at once, nor from
  /// inside a task.
  void run(const std::function<void(int)>& task);

 private:
  void serve(int member);
  /// Runs every part of run `run` that `member` can still claim (its own first).
  void work(int member, std::uint64_t run);
  /// Lets the helpers run on every CPU the process may use except the caller's current one.
  void keepHelpersOffCallersCpu();

  std::atomic<const std::function<void(int)>*> task_{nullptr};
  std::atomic<bool> stopping_{false};
  // The number of the current run (the first is 1); a part is claimed by moving its entry of
  // claimed_ to that number, so a member that wakes up late for a run that is over claims nothing.
  std::atomic<std::uint64_t> run_{0};
  std::unique_ptr<std::atomic<std::uint64_t>[]> claimed_;
  // Bumped to wake the members for a run (32 bits: the width the kernel can wait on directly).
  std::atomic<std::uint32_t> wake_{0};
  // Parts of the current run that have finished.
  std::atomic<std::uint32_t> done_{0};
  std::vector<std::exception_ptr> errors_;  // per part
  std::vector<std::thread> threads_;
  // The CPUs the process may use (empty where not known), and the caller's CPU the helpers were
  // last kept off (-1: none yet).
  std::vector<int> allowed_cpus_;
  int callers_cpu_ = -1;
};

}  // namespace slopenav
