// A periodic realtime thread on Linux (POSIX): SCHED_FIFO at a configurable priority, optional
// CPU affinity, memory locked after the thread exists and its stack and heap are prefaulted, an
// absolute schedule on CLOCK_MONOTONIC, and an explicit overrun policy. What it could not get
// (no privileges: no CAP_SYS_NICE, RLIMIT_RTPRIO = 0, RLIMIT_MEMLOCK too small) it names, call
// and reason, and it runs on as SCHED_OTHER, reporting so.
//
// Host only: the Cortex-M firmware never includes fuzzyarm/rt/ (the core, model, fuzzy, control
// and sim headers include nothing from here). See docs/DESIGN.md, "The realtime loop".
#pragma once

#if !defined(__linux__)
#error "fuzzyarm/rt/periodic_loop.hpp needs Linux (pthread, sched, mlockall, clock_nanosleep)"
#endif

#include <alloca.h>
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "../core/result.hpp"

namespace fuzzyarm {
namespace rt {

using Nanoseconds = std::int64_t;
inline constexpr Nanoseconds kNanosecondsPerSecond = 1000000000;

inline Nanoseconds to_nanoseconds(const timespec& t) noexcept {
  return static_cast<Nanoseconds>(t.tv_sec) * kNanosecondsPerSecond + t.tv_nsec;
}

inline timespec to_timespec(Nanoseconds ns) noexcept {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / kNanosecondsPerSecond);
  t.tv_nsec = static_cast<long>(ns % kNanosecondsPerSecond);
  if (t.tv_nsec < 0) {  // C++ division truncates toward zero; tv_nsec must be in [0, 1e9)
    t.tv_nsec += kNanosecondsPerSecond;
    t.tv_sec -= 1;
  }
  return t;
}

// CLOCK_MONOTONIC now: the clock every deadline and time stamp of this library is on.
inline Nanoseconds monotonic_now() noexcept {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_nanoseconds(t);
}

// Sleeps until the absolute CLOCK_MONOTONIC time `deadline` (at once if it has passed).
// clock_nanosleep returns the error number instead of setting errno. After EINTR (a signal
// handler ran) it sleeps again to the same deadline: the deadline is absolute, so nothing drifts.
// Returns 0, or the error number of any other failure (EINVAL: a time it cannot represent).
inline int sleep_until(Nanoseconds deadline) noexcept {
  const timespec t = to_timespec(deadline);
  int rc = 0;
  do {
    rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);
  } while (rc == EINTR);
  return rc;
}

// The name of an error number (EPERM...) beside strerror's text.
inline const char* errno_name(int error) noexcept {
  switch (error) {
    case EPERM:
      return "EPERM";
    case EINVAL:
      return "EINVAL";
    case ENOMEM:
      return "ENOMEM";
    case EAGAIN:
      return "EAGAIN";
    case ESRCH:
      return "ESRCH";
    case EFAULT:
      return "EFAULT";
    case EINTR:
      return "EINTR";
    default:
      return "error";
  }
}

struct LoopConfig {
  Nanoseconds period = 1000000;  // [ns]; 1 kHz by default
  // SCHED_FIFO priority, 1 to 99 (cyclictest's -p80 by default); 0: SCHED_OTHER, not tried.
  int priority = 80;
  int cpu = -1;                                 // run on this CPU only; -1: no affinity
  bool lock_memory = true;                      // mlockall(MCL_CURRENT | MCL_FUTURE)
  std::size_t stack_size = 1024 * 1024;         // the loop thread's stack [bytes]
  std::size_t stack_prefault = 256 * 1024;      // of it, touched before the lock [bytes]
  std::size_t heap_prefault = 4 * 1024 * 1024;  // heap touched and kept by malloc [bytes] (with the lock)
  // A cycle whose work ends after the next deadline is an overrun; the periods whose deadlines
  // passed are skipped (never run late) and counted. This many overruns in a row: a fault.
  int max_overruns_in_row = 10;
  // Absolute CLOCK_MONOTONIC time of period 0's deadline; 0: one period after run() starts.
  Nanoseconds start = 0;
};

inline Status validate(const LoopConfig& c) noexcept {
  if (c.period < 10000 || c.period > 10 * kNanosecondsPerSecond)
    return Error::make(ErrorKind::invalid_value, "period must be in [10 us, 10 s], got ",
                       static_cast<long long>(c.period), " ns");
  if (c.priority < 0 || c.priority > 99)
    return Error::make(ErrorKind::invalid_value, "priority must be in [0, 99] (0: SCHED_OTHER), got ",
                       c.priority);
  if (c.cpu < -1 || c.cpu >= CPU_SETSIZE)
    return Error::make(ErrorKind::invalid_value, "cpu must be -1 (any) or in [0, ", CPU_SETSIZE, "), got ",
                       c.cpu);
  if (c.stack_size < 64 * 1024)
    return Error::make(ErrorKind::invalid_value, "stack_size must be at least 65536 bytes, got ",
                       static_cast<long long>(c.stack_size));
  if (c.stack_prefault + 32 * 1024 > c.stack_size)
    return Error::make(ErrorKind::invalid_value, "stack_prefault (", static_cast<long long>(c.stack_prefault),
                       " bytes) must leave 32 kB of stack_size (", static_cast<long long>(c.stack_size),
                       " bytes) free");
  if (c.max_overruns_in_row < 1)
    return Error::make(ErrorKind::invalid_value, "max_overruns_in_row must be >= 1, got ",
                       c.max_overruns_in_row);
  return Status::success();
}

// What the loop got of what it asked for.
struct RealtimeSetup {
  bool fifo = false;           // SCHED_FIFO granted (else SCHED_OTHER)
  int priority = 0;            // the SCHED_FIFO priority in use (0 under SCHED_OTHER)
  int cpu = -1;                // the CPU it is pinned to (-1: none)
  bool memory_locked = false;  // mlockall succeeded
  // Each call that failed: its name, its error and what would grant it; empty when granted
  // (or not asked for).
  Error affinity_error, scheduling_error, memory_error;

  bool fell_back() const noexcept {
    return !affinity_error.empty() || !scheduling_error.empty() || !memory_error.empty();
  }
  const char* policy_name() const noexcept { return fifo ? "SCHED_FIFO" : "SCHED_OTHER"; }
};

// One period as the loop's body sees it.
struct Tick {
  std::int64_t index = 0;  // k: deadline = start + k period; skipped periods are never run
  Nanoseconds deadline = 0;
  Nanoseconds woke = 0;  // CLOCK_MONOTONIC when the thread ran again; woke - deadline: latency
  int skipped = 0;       // periods skipped just before this one (the overrun of the last cycle)
};

enum class Next { Continue, Stop };

struct LoopReport {
  RealtimeSetup setup;
  std::int64_t cycles = 0;             // bodies run
  std::int64_t overruns = 0;           // cycles whose work ended after the next deadline
  std::int64_t skipped_periods = 0;    // periods never run because of them
  int max_overruns_in_row = 0;         // the longest run of consecutive overruns
  bool overrun_fault = false;          // stopped: LoopConfig::max_overruns_in_row in a row
  Error fault;                         // why the loop stopped, when not by the body's Stop
  Nanoseconds started = 0, ended = 0;  // period 0's deadline; when the loop returned

  bool ok() const noexcept { return fault.empty(); }
};

namespace detail {

inline void set_call_error(Error& e, const char* call, int error, const char* grant) noexcept {
  e = Error();
  e.append(call);
  e.append(": ");
  e.append(std::strerror(error));
  e.append(" (");
  e.append(errno_name(error));
  e.append(")");
  if (grant && *grant) {
    e.append(", ");
    e.append(grant);
  }
}

// Touches `bytes` of this thread's stack below the caller's frame, one write a page, so those
// pages are mapped (and locked by mlockall) before the first period instead of faulting in one.
inline void __attribute__((noinline)) prefault_stack(std::size_t bytes) noexcept {
  if (bytes == 0) return;
  volatile unsigned char* p = static_cast<volatile unsigned char*>(alloca(bytes));
  for (std::size_t i = 0; i < bytes; i += 4096) p[i] = 0;
  p[bytes - 1] = 0;
}

// Keeps what malloc gets (no trimming, no mmap for large blocks) and touches `bytes` of it, so
// allocations made before the loop (and freed) leave mapped, locked pages behind.
inline void prefault_heap(std::size_t bytes) noexcept {
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  if (bytes == 0) return;
  if (auto* p = static_cast<volatile unsigned char*>(std::malloc(bytes))) {
    for (std::size_t i = 0; i < bytes; i += 4096) p[i] = 0;
    std::free(const_cast<unsigned char*>(p));
  }
}

// Setup inside the loop thread, in the order realtime Linux needs: the thread exists, its affinity
// and scheduling are set, its stack is prefaulted (the heap was, before the thread was created),
// then memory is locked (MCL_CURRENT locks this thread's stack too; MCL_FUTURE what comes later).
inline RealtimeSetup configure_this_thread(const LoopConfig& c) noexcept {
  RealtimeSetup s;
  if (c.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(c.cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc == 0)
      s.cpu = c.cpu;
    else
      set_call_error(s.affinity_error, "pthread_setaffinity_np", rc, "that CPU is not online or not allowed");
  }
  if (c.priority > 0) {
    sched_param param{};
    param.sched_priority = c.priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      s.fifo = true;
      s.priority = c.priority;
    } else {
      rlimit limit{};
      getrlimit(RLIMIT_RTPRIO, &limit);
      Error call = Error::make(ErrorKind::system_call, "pthread_setschedparam(SCHED_FIFO, ", c.priority, ")");
      Error grant =
          Error::make(ErrorKind::system_call, "needs CAP_SYS_NICE or RLIMIT_RTPRIO >= ", c.priority,
                      " (it is ", static_cast<long long>(limit.rlim_cur), "); running as SCHED_OTHER");
      set_call_error(s.scheduling_error, call.message(), rc, grant.message());
    }
  }
  prefault_stack(c.stack_prefault);
  if (c.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      s.memory_locked = true;
    } else {
      const int error = errno;
      rlimit limit{};
      getrlimit(RLIMIT_MEMLOCK, &limit);
      Error grant = Error::make(ErrorKind::system_call,
                                "needs CAP_IPC_LOCK or an RLIMIT_MEMLOCK above the process size (it is ",
                                static_cast<long long>(limit.rlim_cur), " bytes); memory not locked");
      set_call_error(s.memory_error, "mlockall(MCL_CURRENT | MCL_FUTURE)", error, grant.message());
    }
  }
  return s;
}

template <class Body>
struct LoopContext {
  const LoopConfig* config;
  Body* body;
  LoopReport report;
};

// The schedule: sleep to each absolute deadline, run the body, and after an overrun skip the
// deadlines that passed during it: a late period is not run late, it is counted.
template <class Body>
void run_schedule(LoopContext<Body>& ctx) noexcept {
  const LoopConfig& c = *ctx.config;
  LoopReport& r = ctx.report;
  Nanoseconds deadline = c.start != 0 ? c.start : monotonic_now() + c.period;
  r.started = deadline;
  int in_row = 0, skipped = 0;
  for (std::int64_t k = 0;; ++k) {
    if (const int rc = sleep_until(deadline); rc != 0) {
      r.fault = Error::make(ErrorKind::system_call,
                            "clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME): ", std::strerror(rc));
      break;
    }
    Tick tick;
    tick.index = k;
    tick.deadline = deadline;
    tick.woke = monotonic_now();
    tick.skipped = skipped;
    const Next next = (*ctx.body)(tick);
    ++r.cycles;
    if (next == Next::Stop) break;
    const Nanoseconds end = monotonic_now();
    deadline += c.period;
    skipped = 0;
    if (end > deadline) {  // overrun: the deadlines up to `end` passed while this period ran
      skipped = static_cast<int>((end - deadline) / c.period) + 1;
      deadline += skipped * c.period;
      k += skipped;
      ++r.overruns;
      r.skipped_periods += skipped;
      if (++in_row > r.max_overruns_in_row) r.max_overruns_in_row = in_row;
      if (in_row >= c.max_overruns_in_row) {
        r.overrun_fault = true;
        r.fault = Error::make(ErrorKind::deadline_missed, in_row,
                              " overruns in a row (a period's work ended after the next deadline); stopped");
        break;
      }
    } else {
      in_row = 0;
    }
  }
  r.ended = monotonic_now();
}

template <class Body>
void* loop_thread(void* arg) noexcept {
  auto& ctx = *static_cast<LoopContext<Body>*>(arg);
  ctx.report.setup = configure_this_thread(*ctx.config);
  run_schedule(ctx);
  return nullptr;
}

}  // namespace detail

// Runs `body` once a period in a new thread and returns when the body says Stop or the loop
// faults (its report says which, and what realtime setup it got). Body: callable as
// `Next body(const Tick&) noexcept`; it is run by reference, so its state is the caller's after
// the return. Allocation-free inside the schedule; the thread's creation and the heap prefault
// happen before the first period. Memory stays locked only while the loop runs (munlockall).
template <class Body>
LoopReport run_periodic(const LoopConfig& config, Body& body) noexcept {
  detail::LoopContext<Body> ctx{&config, &body, LoopReport{}};
  if (Status s = validate(config); !s) {
    ctx.report.fault = s.error();
    return ctx.report;
  }
  if (config.lock_memory) detail::prefault_heap(config.heap_prefault);  // part of locking memory
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, config.stack_size);
  pthread_t thread;
  const int rc = pthread_create(&thread, &attr, &detail::loop_thread<Body>, &ctx);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    ctx.report.fault = Error::make(ErrorKind::system_call, "pthread_create: ", std::strerror(rc));
    return ctx.report;
  }
  pthread_join(thread, nullptr);
  if (ctx.report.setup.memory_locked) munlockall();
  return ctx.report;
}

}  // namespace rt
}  // namespace fuzzyarm
