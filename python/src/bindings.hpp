#pragma once
#include <pybind11/pybind11.h>

#include <sys/resource.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <fstream>
#include <fuzzyarm/core/joint_count.hpp>
#include <fuzzyarm/core/result.hpp>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace fuzzyarm_py {
namespace py = pybind11;

// The fixed joint counts the extension is compiled for (arms, controllers, simulator: the fast
// paths); each also needs its python/src/kernels/sim_kernels_<N>.cpp. Exposed as
// fuzzyarm._core.BOUND_DOFS. Adding 7 (with the joint-chain model of the same change) cost about
// 58 s of compiler CPU time, +19 %: its kernel 15 s, bind_control 47 -> 67 s, bind_model 39 ->
// 54 s, bind_simulator 25 -> 33 s.
using BoundDofs = std::integer_sequence<int, 2, 6, 7>;
// Every other count, 1 to kMaxJoints, runs through one more instantiation, N = kAnyJoints
// (core/joint_count.hpp): the classes ArmAny, PIDAny, ..., SimulationOptionsAny,
// simulateAny (kernels/sim_kernels_any.cpp).
using BoundModels = std::integer_sequence<int, 2, 6, 7, fuzzyarm::kAnyJoints>;

// f(std::integral_constant<int, N>{}) for every N of the sequence (the fixed ones by default).
template <class F, int... N>
void for_each_bound_dof(F&& f, std::integer_sequence<int, N...>) {
  (f(std::integral_constant<int, N>{}), ...);
}
template <class F>
void for_each_bound_dof(F&& f) {
  for_each_bound_dof(f, BoundDofs{});
}
// Every bound instantiation: the fixed counts, then the run-time count.
template <class F>
void for_each_bound_model(F&& f) {
  for_each_bound_dof(f, BoundModels{});
}

// The class-name suffix of an instantiation: "6" for Arm6, "Any" for ArmAny.
template <int N>
std::string dof_suffix() {
  return N == fuzzyarm::kAnyJoints ? std::string("Any") : std::to_string(N);
}

void bind_model(py::module_& m);
void bind_fuzzy(py::module_& m);
void bind_basis(py::module_& m);  // fuzzyarm._core.fuzzy.BasisExpansion
void bind_control(py::module_& m);
// fuzzyarm._core.sim (the simulation building blocks) is filled by two files:
void bind_signals(py::module_& sim);
void bind_metrics(py::module_& sim);
void bind_simulator(py::module_& m);

// A core Error, thrown as a C++ exception: it may be raised where the GIL is released (inside a
// simulation call), so no Python object is made here; module.cpp's translator turns it, at the
// boundary, into the exception it has always been (ValueError; MemoryError for out_of_memory)
// with the kind as the exception's `kind` attribute (fuzzyarm.ErrorKind).
struct CoreError : std::runtime_error {
  CoreError(const std::string& message, fuzzyarm::ErrorKind error_kind)
      : std::runtime_error(message), kind(error_kind) {}
  fuzzyarm::ErrorKind kind;
};

[[noreturn]] inline void raise_error(const fuzzyarm::Error& e, const std::string& prefix = {}) {
  throw CoreError(prefix + e.message(), e.kind());
}

// A core Result becomes its value, or raise_error's exception.
template <class T>
T unwrap(fuzzyarm::Result<T>&& r) {
  if (!r.ok()) raise_error(r.error());
  return std::move(r.value());
}
inline void unwrap(const fuzzyarm::Status& s) {
  if (!s.ok()) raise_error(s.error());
}

// A number argument: anything Python turns into a float (int, float, numpy scalars, 0-d arrays),
// else a TypeError naming `name`; pybind11's own cast would say "incompatible function arguments".
inline double number_arg(py::handle value, const std::string& name) {
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::type_error(name + " must be a number, got " + py::repr(value).cast<std::string>());
  }
  return v;
}

// Bytes the system can still give this process: Linux MemAvailable (physical memory
// elsewhere), and no more than what an address-space limit (ulimit -v) leaves.
inline double available_memory_bytes() {
  double available =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") {
      available = kib * 1024.0;
      break;
    }
    meminfo.ignore(256, '\n');
  }
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    double pages = 0;
    std::ifstream("/proc/self/statm") >> pages;  // first field: the address space in use
    available = std::min(
        available, static_cast<double>(limit.rlim_cur) - pages * static_cast<double>(sysconf(_SC_PAGESIZE)));
  }
  return available;
}

// Raises MemoryError for a run that needs `bytes` and cannot have them, naming both.
[[noreturn]] inline void raise_memory_error(double bytes, double available, const std::string& what,
                                            const char* hint = "shorten the run or pass record=False") {
  const std::string message =
      what + " needs " + std::to_string(static_cast<long long>(bytes / 1e6)) + " MB but only " +
      std::to_string(static_cast<long long>(std::max(0.0, available) / 1e6)) + " MB are available; " + hint;
  PyErr_SetString(PyExc_MemoryError, message.c_str());
  throw py::error_already_set();
}

// MemoryError before a run starts when it would need more than the system has.
inline void check_memory(double bytes, const std::string& what,
                         const char* hint = "shorten the run or pass record=False") {
  const double available = available_memory_bytes();
  if (bytes > available) raise_memory_error(bytes, available, what, hint);
}

// An integer argument: Python int or numpy integer (not bool, not float), at least `min`.
inline long long integer_arg(py::handle value, const std::string& name, long long min) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(name + " must be an integer, got " + py::repr(value).cast<std::string>());
  long long v = 0;
  try {
    v = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr())).cast<long long>();
  } catch (const py::cast_error&) {
    throw py::value_error(name + " is out of range: " + py::repr(value).cast<std::string>());
  }
  if (v < min)
    throw py::value_error(name + " must be >= " + std::to_string(min) + ", got " + std::to_string(v));
  return v;
}

// Work this long or longer runs off the calling thread so Ctrl-C can stop it (see run_cancellable).
inline constexpr double kCancellableWork = 2e5;

// Runs work() with the GIL released on a helper thread while the calling thread checks for
// Python signals (Ctrl-C) every 20 ms. On a signal it sets `cancel` (the work polls it every
// few thousand steps), waits for the work to stop and raises the signal's exception
// (KeyboardInterrupt). Signals reach Python only on the main thread, so only a call from the
// main thread is cancellable; elsewhere this just runs the work. Exceptions from work() (e.g.
// std::bad_alloc -> MemoryError) are rethrown here.
template <class F>
auto run_cancellable(std::atomic<bool>& cancel, F&& work) -> decltype(work()) {
  using R = decltype(work());
  std::optional<R> result;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false, interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work());
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        interrupted = PyErr_CheckSignals() != 0;  // leaves the exception set on this thread
      }
      if (interrupted) cancel.store(true);
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}
}  // namespace fuzzyarm_py
