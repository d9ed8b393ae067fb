// Shared helpers for the benchmark executables: a counting global operator new (define
// FUZZYARM_BENCH_COUNT_ALLOCATIONS in exactly one translation unit of a binary before including
// this header), a median-of-repeats timer for the peer comparisons, and deterministic inputs.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <new>
#include <vector>

namespace fuzzyarm_bench {

// Heap allocations made through operator new since program start (all threads).
inline std::atomic<std::uint64_t>& allocation_counter() noexcept {
  static std::atomic<std::uint64_t> n{0};
  return n;
}

// SplitMix64: cheap, deterministic, allocation-free inputs.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) noexcept {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }
};

// This thread's CPU time in ns (the machine is shared: wall time counts other processes' turns).
inline double thread_cpu_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

// Median over `repeats` runs of the thread CPU time per call of fn(i), i = 0..calls-1, in ns.
template <class F>
double median_ns_per_call(F&& fn, long calls, int repeats) {
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(repeats));
  for (int r = 0; r < repeats; ++r) {
    const double a = thread_cpu_ns();
    for (long i = 0; i < calls; ++i) fn(i);
    const double b = thread_cpu_ns();
    t.push_back((b - a) / static_cast<double>(calls));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace fuzzyarm_bench

#ifdef FUZZYARM_BENCH_COUNT_ALLOCATIONS
// Replaceable global allocation functions that count every call. Sized/aligned deletes forward
// to free: every new below allocates with malloc or aligned_alloc.
namespace fuzzyarm_bench::detail {
inline void* counted_alloc(std::size_t n) {
  allocation_counter().fetch_add(1, std::memory_order_relaxed);
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
inline void* counted_aligned(std::size_t n, std::size_t al) {
  allocation_counter().fetch_add(1, std::memory_order_relaxed);
  const std::size_t size = ((n ? n : 1) + al - 1) / al * al;
  void* p = std::aligned_alloc(al, size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace fuzzyarm_bench::detail
void* operator new(std::size_t n) {
  return fuzzyarm_bench::detail::counted_alloc(n);
}
void* operator new[](std::size_t n) {
  return fuzzyarm_bench::detail::counted_alloc(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  fuzzyarm_bench::allocation_counter().fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  fuzzyarm_bench::allocation_counter().fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t al) {
  return fuzzyarm_bench::detail::counted_aligned(n, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t n, std::align_val_t al) {
  return fuzzyarm_bench::detail::counted_aligned(n, static_cast<std::size_t>(al));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
#endif
