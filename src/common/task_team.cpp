#include "slopenav/common/task_team.hpp"

#include <stdexcept>
#include <string>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace slopenav {

namespace {

// Waits until `value` differs from `old`: spins first, since the stages of a computation
// follow each other within microseconds (2,048 pauses: ~50 us on the development machine),
// then blocks in the kernel.
void awaitChange(const std::atomic<std::uint32_t>& value, std::uint32_t old) {
  constexpr int kSpins = 2048;
  for (int i = 0; i < kSpins; ++i) {
    if (value.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}

}  // namespace

TaskTeam::TaskTeam(int members) {
  if (members < 1 || members > kMaxMembers) {
    throw std::invalid_argument("task team: members must be in [1, " + std::to_string(kMaxMembers) +
                                "], got " + std::to_string(members));
  }
  errors_.resize(static_cast<std::size_t>(members));
  claimed_ = std::make_unique<std::atomic<std::uint64_t>[]>(static_cast<std::size_t>(members));
  for (int k = 0; k < members; ++k) claimed_[static_cast<std::size_t>(k)].store(0, std::memory_order_relaxed);
  threads_.reserve(static_cast<std::size_t>(members - 1));
  for (int k = 1; k < members; ++k) threads_.emplace_back([this, k] { serve(k); });
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (CPU_ISSET(cpu, &set)) allowed_cpus_.push_back(cpu);
    }
  }
#endif
}

TaskTeam::~TaskTeam() {
  stopping_.store(true, std::memory_order_release);
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void TaskTeam::work(int member, std::uint64_t run) {
  const int parts = size();
  for (int i = 0; i < parts; ++i) {
    const int part = (member + i) % parts;
    std::atomic<std::uint64_t>& claim = claimed_[static_cast<std::size_t>(part)];
    std::uint64_t seen = claim.load(std::memory_order_acquire);
    // Every part of every earlier run was claimed, so an unclaimed part holds run - 1.
    if (seen != run - 1 || !claim.compare_exchange_strong(seen, run, std::memory_order_acq_rel)) continue;
    try {
      (*task_.load(std::memory_order_acquire))(part);
    } catch (...) {
      errors_[static_cast<std::size_t>(part)] = std::current_exception();
    }
    if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == static_cast<std::uint32_t>(parts))
      done_.notify_all();
  }
}

void TaskTeam::serve(int member) {
  std::uint32_t seen = 0;
  for (;;) {
    awaitChange(wake_, seen);
    seen = wake_.load(std::memory_order_acquire);
    if (stopping_.load(std::memory_order_acquire)) return;
    work(member, run_.load(std::memory_order_acquire));
  }
}

void TaskTeam::keepHelpersOffCallersCpu() {
#if defined(__linux__)
  if (threads_.empty() || allowed_cpus_.size() < 2) return;
  const int cpu = sched_getcpu();
  // One system call per helper when the caller has moved, none otherwise.
  if (cpu < 0 || cpu == callers_cpu_) return;
  callers_cpu_ = cpu;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int allowed : allowed_cpus_) {
    if (allowed != cpu) CPU_SET(allowed, &set);
  }
  for (std::thread& t : threads_) pthread_setaffinity_np(t.native_handle(), sizeof(set), &set);
#endif
}

void TaskTeam::run(const std::function<void(int)>& task) {
  keepHelpersOffCallersCpu();
  for (std::exception_ptr& e : errors_) e = nullptr;
  done_.store(0, std::memory_order_relaxed);
  task_.store(&task, std::memory_order_relaxed);
  const std::uint64_t run = run_.load(std::memory_order_relaxed) + 1;
  run_.store(run, std::memory_order_release);
  if (!threads_.empty()) {
    wake_.fetch_add(1, std::memory_order_release);
    wake_.notify_all();
  }
  work(0, run);
  const auto parts = static_cast<std::uint32_t>(size());
  for (std::uint32_t finished; (finished = done_.load(std::memory_order_acquire)) != parts;)
    awaitChange(done_, finished);
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace slopenav
