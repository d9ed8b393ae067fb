// FuzzyPDGravity at 1 kHz in a realtime thread against the Pelican arm simulated in another
// process, over UDP on the loopback interface, through the installed fuzzyarm CMake package.
//
//   realtime_loop [run] [options]   the controller, with the plant started as a child process
//   realtime_loop control [options] the controller alone: waits for a plant on --port
//   realtime_loop plant --port P    the plant alone: the simulator stepping in real time
//
// Each side runs fuzzyarm::rt::run_periodic (SCHED_FIFO, memory locked, absolute deadlines;
// SCHED_OTHER and a message naming the failed call without the privileges). The plant sends
// state k at period k's deadline, waits for command k until --torque-deadline and holds it over
// [k, k+1) (the zero-order hold of sim.simulate), or holds the last command it got. The
// controller waits for state k until --state-wait after the deadline; a state that is late,
// lost or bad gets no update(), the plant holds the last torque, and after --max-lost in a row
// the controller stops commanding and says so. The plant stops on its own watchdog. Each side
// prints one line of JSON on stdout at the end (its counters and timing statistics) and, with
// --log, a CSV line per period. Wire format: fuzzyarm/rt/wire.hpp. docs/DESIGN.md, "The
// realtime loop", explains every counter.
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>
#include <fuzzyarm/rt/periodic_loop.hpp>
#include <fuzzyarm/rt/udp_link.hpp>
#include <fuzzyarm/rt/wire.hpp>
#include <fuzzyarm/sim/metrics.hpp>
#include <fuzzyarm/sim/reference.hpp>
#include <new>
#include <vector>

// Every operator new of the process is counted, so the summary can say that the periodic loop
// allocated nothing (the count over the loop's periods).
namespace {
std::atomic<unsigned long> g_allocations{0};
void* counted(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  std::abort();  // built without exceptions
}
}  // namespace
void* operator new(std::size_t n) {
  return counted(n);
}
void* operator new[](std::size_t n) {
  return counted(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return counted(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return counted(n);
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

namespace {

using namespace fuzzyarm;
using rt::Nanoseconds;
using Vec = Eigen::Vector2d;
using Controller = FuzzyPDGravity<2, double>;
using rt::PacketCheck;
using rt::PacketKind;
constexpr int kJoints = 2;
constexpr int kExitFault = 3;  // stopped by a fault (lost states, watchdog, overruns)

struct Options {
  const char* mode = "run";
  int port = 0;             // the controller's UDP port on 127.0.0.1 (0: any free one)
  double seconds = 1.0;     // the run's duration (the plant's; the controller's log capacity)
  int priority = 80;        // SCHED_FIFO priority of the controller (0: SCHED_OTHER)
  int plant_priority = 80;  // and of the plant
  int cpu = -1, plant_cpu = -1;
  bool lock_memory = true;
  double state_wait = 0.5;       // [periods] after the deadline the controller waits for state k
  double torque_deadline = 0.9;  // [periods] after the deadline the plant waits for command k
  int max_lost = 20;             // states missing in a row before the controller stops commanding
  int watchdog = 20;             // periods without a command before the plant stops
  int max_overruns = 10;         // overruns in a row before a loop faults
  // Fault injection at the plant (every Nth state, 0: off): not sent, sent after the
  // controller's window, sent damaged, sent again after the next one.
  int drop_every = 0, delay_every = 0, corrupt_every = 0, replay_every = 0;
  // And a stall of the plant's loop in its last period, as a VM stall there would (0: off) [ms].
  int end_stall_ms = 0;
  Vec target = Vec(3.14159265358979 / 10, 3.14159265358979 / 30);  // the step [rad]
  const char* log = nullptr;                                       // this side's CSV, a line per period
  const char* plant_log = nullptr;                                 // run: the plant's
  bool quiet = false;
};

constexpr double kTs = 1e-3;
constexpr Nanoseconds kPeriod = 1000000;

void note(const Options& o, const char* role, const char* text) {
  if (!o.quiet) std::fprintf(stderr, "[%s] %s\n", role, text);
}

[[noreturn]] void usage_error(const char* what, const char* value) {
  std::fprintf(stderr, "realtime_loop: error: %s%s%s (see the comment at the top of realtime_loop.cpp)\n",
               what, value ? " " : "", value ? value : "");
  std::exit(2);
}

double number(const char* name, const char* text, double lo, double hi) {
  char* end = nullptr;
  const double v = text ? std::strtod(text, &end) : NAN;
  if (!text || end == text || *end != '\0' || !(v >= lo && v <= hi)) {
    char what[160];
    std::snprintf(what, sizeof what, "%s must be a number in [%g, %g], got", name, lo, hi);
    usage_error(what, text ? text : "nothing");
  }
  return v;
}
int integer(const char* name, const char* text, int lo, int hi) {
  const double v = number(name, text, lo, hi);
  if (v != std::floor(v)) usage_error(name, "must be an integer");
  return static_cast<int>(v);
}

Options parse(int argc, char** argv) {
  Options o;
  int i = 1;
  if (i < argc && argv[i][0] != '-') o.mode = argv[i++];
  if (std::strcmp(o.mode, "run") && std::strcmp(o.mode, "control") && std::strcmp(o.mode, "plant"))
    usage_error("the mode must be run, control or plant, got", o.mode);
  for (; i < argc; ++i) {
    const char* key = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    auto is = [&](const char* k) { return std::strcmp(key, k) == 0; };
    if (is("--no-lock")) {
      o.lock_memory = false;
      continue;
    }
    if (is("--quiet")) {
      o.quiet = true;
      continue;
    }
    ++i;
    if (is("--port"))
      o.port = integer(key, value, 0, 65535);
    else if (is("--seconds"))
      o.seconds = number(key, value, 0.01, 3600);
    else if (is("--priority"))
      o.priority = integer(key, value, 0, 99);
    else if (is("--plant-priority"))
      o.plant_priority = integer(key, value, 0, 99);
    else if (is("--cpu"))
      o.cpu = integer(key, value, -1, 1023);
    else if (is("--plant-cpu"))
      o.plant_cpu = integer(key, value, -1, 1023);
    else if (is("--state-wait"))
      o.state_wait = number(key, value, 0.05, 0.95);
    else if (is("--torque-deadline"))
      o.torque_deadline = number(key, value, 0.05, 0.95);
    else if (is("--max-lost"))
      o.max_lost = integer(key, value, 1, 100000);
    else if (is("--watchdog"))
      o.watchdog = integer(key, value, 1, 100000);
    else if (is("--max-overruns"))
      o.max_overruns = integer(key, value, 1, 100000);
    else if (is("--drop-every"))
      o.drop_every = integer(key, value, 0, 1000000);
    else if (is("--delay-every"))
      o.delay_every = integer(key, value, 0, 1000000);
    else if (is("--corrupt-every"))
      o.corrupt_every = integer(key, value, 0, 1000000);
    else if (is("--replay-every"))
      o.replay_every = integer(key, value, 0, 1000000);
    else if (is("--end-stall-ms"))
      o.end_stall_ms = integer(key, value, 0, 1000);
    else if (is("--target")) {
      double a = 0, b = 0;
      if (!value || std::sscanf(value, "%lf,%lf", &a, &b) != 2 || !std::isfinite(a) || !std::isfinite(b) ||
          std::abs(a) > 3.2 || std::abs(b) > 3.2)
        usage_error("--target must be two angles in [-3.2, 3.2] rad as q1,q2, got",
                    value ? value : "nothing");
      o.target = Vec(a, b);
    } else if (is("--log") || is("--plant-log")) {
      if (!value) usage_error(key, "needs a file name");
      (is("--log") ? o.log : o.plant_log) = value;
    } else {
      usage_error("unknown option", key);
    }
  }
  if (o.torque_deadline <= o.state_wait)
    usage_error("--torque-deadline must be later than --state-wait", nullptr);
  return o;
}

rt::LoopConfig loop_config(const Options& o, int priority, int cpu, Nanoseconds start) {
  rt::LoopConfig c;
  c.period = kPeriod;
  c.priority = priority;
  c.cpu = cpu;
  c.lock_memory = o.lock_memory;
  c.max_overruns_in_row = o.max_overruns;
  c.start = start;
  return c;
}

// min, mean, p99, p99.9, max of a sample (sorted here; after the loop), in microseconds.
void print_stats(std::FILE* f, const char* name, std::vector<Nanoseconds> v) {
  std::fprintf(f, "\"%s\": ", name);
  if (v.empty()) {
    std::fprintf(f, "null");
    return;
  }
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (Nanoseconds x : v) sum += static_cast<double>(x);
  auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))] / 1e3; };
  std::fprintf(
      f, "{\"count\": %zu, \"min\": %.3f, \"mean\": %.3f, \"p99\": %.3f, \"p999\": %.3f, \"max\": %.3f}",
      v.size(), v.front() / 1e3, sum / v.size() / 1e3, at(0.99), at(0.999), v.back() / 1e3);
}

// The calls that failed in the loop's setup, "; " between two.
void fallback_text(const rt::RealtimeSetup& s, char* out, std::size_t size) {
  out[0] = '\0';
  for (const Error* e : {&s.affinity_error, &s.scheduling_error, &s.memory_error}) {
    if (e->empty()) continue;
    const std::size_t used = std::strlen(out);
    std::snprintf(out + used, size - used, "%s%s", used ? "; " : "", e->message());
  }
}

void print_setup(std::FILE* f, const rt::LoopReport& r) {
  char fallback[3 * Error::kCapacity + 8];
  fallback_text(r.setup, fallback, sizeof fallback);
  std::fprintf(
      f, "\"policy\": \"%s\", \"priority\": %d, \"cpu\": %d, \"memory_locked\": %s, \"fallback\": \"",
      r.setup.policy_name(), r.setup.priority, r.setup.cpu, r.setup.memory_locked ? "true" : "false");
  for (const char* c = fallback; *c; ++c)
    if (*c != '"' && *c != '\\') std::fputc(*c, f);
  std::fprintf(
      f, "\", \"cycles\": %lld, \"overruns\": %lld, \"skipped_periods\": %lld, \"max_overruns_in_row\": %d",
      static_cast<long long>(r.cycles), static_cast<long long>(r.overruns),
      static_cast<long long>(r.skipped_periods), r.max_overruns_in_row);
}

void report_setup(const Options& o, const char* role, const rt::LoopReport& r) {
  char fallback[3 * Error::kCapacity + 8];
  fallback_text(r.setup, fallback, sizeof fallback);
  char line[sizeof fallback + 96];
  if (!r.setup.fell_back())
    std::snprintf(line, sizeof line, "realtime: %s priority %d, memory %s%s", r.setup.policy_name(),
                  r.setup.priority, r.setup.memory_locked ? "locked" : "not locked (not asked)",
                  r.setup.cpu >= 0 ? ", pinned" : "");
  else
    std::snprintf(line, sizeof line, "realtime: %s, memory %s; fallback: %s", r.setup.policy_name(),
                  r.setup.memory_locked ? "locked" : "not locked", fallback);
  note(o, role, line);
}

// ---------------------------------------------------------------------------------------------
// The controller.

struct ControlCycle {  // one period, for the log
  std::int64_t sequence;
  Nanoseconds latency, compute, state_delay;  // compute and state_delay: -1 without a state
};

struct ControlSide {
  ControlSide(const Options& options, rt::UdpLink& udp, const Controller& c, const sim::StepReference<2>& r)
      : o(options), link(udp), controller(c), reference(r) {}

  const Options& o;
  rt::UdpLink& link;
  Controller controller;
  sim::StepReference<2> reference;
  // Counters (docs/DESIGN.md, "The realtime loop").
  long received = 0;                 // states applied: one update() each
  long missing = 0;                  // periods without a state applied (lost, late, bad or skipped)
  long late = 0;                     // valid states that came after their window (never applied)
  long bad[rt::kPacketChecks] = {};  // by PacketCheck
  long sequence_back = 0;            // a sequence at or below one seen (replayed, reordered)
  long send_failures = 0;
  int lost_in_row = 0, max_lost_in_row = 0;
  std::uint64_t highest = 0;  // highest sequence seen + 1 (0: none yet)
  std::int64_t last_applied = -1;
  std::int64_t last_applied_tick = -1;
  std::int64_t stop_tick = -1;
  bool ended_by_plant = false, stopped_commanding = false;
  unsigned long allocations_before = 0, allocations_after = 0;
  std::vector<ControlCycle> cycles;
  unsigned char buffer[rt::kMaxPacketBytes + 64];

  rt::Next operator()(const rt::Tick& t) noexcept {
    if (t.index == 0) allocations_before = g_allocations.load();
    const std::int64_t expected = t.index;  // the plant's state k belongs to period k
    if (t.skipped) note_missing(t.skipped);
    const Nanoseconds window = t.deadline + static_cast<Nanoseconds>(o.state_wait * kPeriod);
    ArmState<2> x, candidate;  // x: the state applied; candidate: each packet, until it is judged
    bool found = false, end = false;
    Nanoseconds arrived = 0;
    std::int64_t end_sequence = 0;
    for (;;) {
      long n;
      while ((n = link.receive(buffer, sizeof buffer)) >= 0) {
        const Nanoseconds now = rt::monotonic_now();
        rt::PacketHeader h;
        PacketCheck c = rt::decode_header(buffer, static_cast<std::size_t>(n), kJoints, h);
        if (c == PacketCheck::Ok && h.kind == PacketKind::Hello) continue;  // sent before our start
        if (c == PacketCheck::Ok && h.kind == PacketKind::End) {
          end = true;
          end_sequence = static_cast<std::int64_t>(h.sequence);
          break;
        }
        if (c == PacketCheck::Ok) c = rt::decode_state_values(buffer, h, candidate);
        if (c != PacketCheck::Ok) {
          ++bad[static_cast<int>(c)];
          continue;
        }
        if (h.sequence < highest) {
          ++sequence_back;
          continue;
        }
        highest = h.sequence + 1;
        const auto k = static_cast<std::int64_t>(h.sequence);
        if (k < expected || now > h.stamp + static_cast<Nanoseconds>(o.state_wait * kPeriod)) {
          ++late;  // its period's window has passed: it will never be applied
          continue;
        }
        // A later state while this period is still served: this period ran late, the next one is
        // skipped as an overrun, so that state is never applied either.
        if (k > expected) {
          ++late;
          continue;
        }
        found = true;
        x = candidate;
        arrived = now;
      }
      if (found || end || !link.wait_until(window)) break;
    }
    if (found) {
      const int periods = last_applied < 0 ? 1 : static_cast<int>(expected - last_applied);
      const auto r = reference.at(static_cast<double>(expected) * kTs);
      JointReference<2> ref;
      ref.q = r.q;
      ref.qd = r.qd;
      ref.qdd = r.qdd;
      const Nanoseconds c0 = rt::monotonic_now();
      const Vec tau = controller.update(x, ref, periods);
      const Nanoseconds c1 = rt::monotonic_now();
      const std::size_t size = rt::encode_command(buffer, static_cast<std::uint64_t>(expected), c1, tau);
      if (!link.send(buffer, size)) ++send_failures;
      ++received;
      lost_in_row = 0;
      last_applied = expected;
      last_applied_tick = t.index;
      log(t, expected, c1 - c0, arrived - t.deadline);
    } else if (end) {
      if (end_sequence > expected) note_missing(static_cast<int>(end_sequence - expected));
      // An end that came late: the periods after the plant's last state were counted missing as
      // they passed, but they had no state to miss (every state is received or missing, once).
      if (end_sequence < expected) missing -= expected - end_sequence;
      ended_by_plant = true;
    } else {
      note_missing(1);
      log(t, expected, -1, -1);
    }
    const bool stop = end || lost_in_row >= o.max_lost;
    if (stop) {
      stopped_commanding = !end;
      stop_tick = t.index;
      allocations_after = g_allocations.load();
    }
    return stop ? rt::Next::Stop : rt::Next::Continue;
  }

  void note_missing(int periods) noexcept {
    missing += periods;
    lost_in_row += periods;
    max_lost_in_row = std::max(max_lost_in_row, lost_in_row);
  }
  void log(const rt::Tick& t, std::int64_t k, Nanoseconds compute, Nanoseconds delay) noexcept {
    if (cycles.size() < cycles.capacity()) cycles.push_back({k, t.woke - t.deadline, compute, delay});
  }
};

// Waits for the plant's hello, answers start with period 0's deadline, returns it (0: none came).
Nanoseconds handshake_control(const Options& o, rt::UdpLink& link) {
  unsigned char buf[rt::kMaxPacketBytes + 64];
  const Nanoseconds give_up = rt::monotonic_now() + 10 * rt::kNanosecondsPerSecond;
  while (link.wait_until(give_up)) {
    int from = 0;
    const long n = link.receive(buf, sizeof buf, &from);
    rt::PacketHeader h;
    if (n < 0 || rt::decode_header(buf, static_cast<std::size_t>(n), kJoints, h) != PacketCheck::Ok ||
        h.kind != PacketKind::Hello)
      continue;
    if (Status s = link.connect_to(from); !s) {
      note(o, "control", s.error().message());
      return 0;
    }
    // Time for both sides to set up their threads and lock their memory before period 0.
    const Nanoseconds start = rt::monotonic_now() + 200 * kPeriod;
    const std::size_t size = rt::encode_control(buf, PacketKind::Start, kJoints, 0, start);
    link.send(buf, size);
    return start;
  }
  return 0;
}

int run_control(const Options& o, rt::UdpLink& link, pid_t plant) {
  auto arm = pelican<double>();
  if (!arm) return 1;
  auto controller = Controller::create(*arm, Controller::defaults_for(*arm));
  auto reference = sim::StepReference<2>::make(Vec::Zero(), o.target);
  if (!controller || !reference) {
    note(o, "control", (controller ? reference.error() : controller.error()).message());
    return 1;
  }
  ControlSide side(o, link, *controller, *reference);
  side.cycles.reserve(static_cast<std::size_t>(o.seconds / kTs) + 1000);
  const Nanoseconds start = handshake_control(o, link);
  if (start == 0) {
    note(o, "control", "no plant said hello within 10 s; stopped");
    return kExitFault;
  }
  const rt::LoopReport report = rt::run_periodic(loop_config(o, o.priority, o.cpu, start), side);
  report_setup(o, "control", report);
  int status = 0;
  if (!report.ok()) {
    char line[Error::kCapacity + 32];
    std::snprintf(line, sizeof line, "loop fault: %s", report.fault.message());
    note(o, "control", line);
    status = kExitFault;
  }
  if (side.stopped_commanding) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "no state from the plant for %d periods in a row (the last applied was state %lld); "
                  "stopped commanding",
                  side.lost_in_row, static_cast<long long>(side.last_applied));
    note(o, "control", line);
    status = kExitFault;
  } else if (side.ended_by_plant) {
    note(o, "control", "the plant ended the run");
  }
  if (plant > 0) {
    int plant_status = 0;
    waitpid(plant, &plant_status, 0);
    if (!WIFEXITED(plant_status) || WEXITSTATUS(plant_status) != 0) status = status ? status : kExitFault;
  }
  std::vector<Nanoseconds> latency, compute, delay;
  for (const ControlCycle& c : side.cycles) {
    latency.push_back(c.latency);
    if (c.compute >= 0) compute.push_back(c.compute);
    if (c.state_delay >= 0) delay.push_back(c.state_delay);
  }
  std::printf("{\"role\": \"control\", ");
  print_setup(stdout, report);
  long bad_total = 0;
  std::printf(", \"bad\": {");
  for (int c = 1; c < rt::kPacketChecks; ++c) {
    std::printf("%s\"%s\": %ld", c > 1 ? ", " : "", rt::to_string(static_cast<PacketCheck>(c)), side.bad[c]);
    bad_total += side.bad[c];
  }
  std::printf(
      "}, \"bad_total\": %ld, \"sequence_back\": %ld, \"received\": %ld, \"missing\": %ld, \"late\": %ld, "
      "\"max_lost_in_row\": %d, \"send_failures\": %ld, \"ended_by_plant\": %s, \"stopped_commanding\": %s, "
      "\"last_applied\": %lld, \"stop_after_last_state\": %lld, \"allocations_in_loop\": %lu, \"fault\": "
      "\"%s\", ",
      bad_total, side.sequence_back, side.received, side.missing, side.late, side.max_lost_in_row,
      side.send_failures, side.ended_by_plant ? "true" : "false", side.stopped_commanding ? "true" : "false",
      static_cast<long long>(side.last_applied),
      static_cast<long long>(side.stop_tick >= 0 ? side.stop_tick - side.last_applied_tick : -1),
      side.allocations_after - side.allocations_before, report.fault.message());
  print_stats(stdout, "latency_us", latency);
  std::printf(", ");
  print_stats(stdout, "compute_us", compute);
  std::printf(", ");
  print_stats(stdout, "state_delay_us", delay);
  std::printf("}\n");
  std::fflush(stdout);
  if (o.log) {
    if (std::FILE* f = std::fopen(o.log, "w")) {
      std::fprintf(f, "sequence,latency_ns,compute_ns,state_delay_ns\n");
      for (const ControlCycle& c : side.cycles)
        std::fprintf(f, "%lld,%lld,%lld,%lld\n", static_cast<long long>(c.sequence),
                     static_cast<long long>(c.latency), static_cast<long long>(c.compute),
                     static_cast<long long>(c.state_delay));
      std::fclose(f);
    } else {
      note(o, "control", "cannot write the --log file");
      status = status ? status : 1;
    }
  }
  return status;
}

// ---------------------------------------------------------------------------------------------
// The plant.

// What happened to state k (bits): how it was sent, and whether a command answered it in time
// (applied) or at all (answered).
enum StateFlag : unsigned char {
  kDropped = 1,
  kDelayed = 2,
  kCorrupted = 4,
  kReplayed = 8,
  kApplied = 16,
  kAnswered = 32
};

struct PlantCycle {
  std::int64_t sequence;
  Nanoseconds latency, round_trip;  // round_trip: -1 when no command came in time
};

struct PlantSide {
  PlantSide(const Options& options, rt::UdpLink& udp, const Arm<2, double>& a, const sim::StepReference<2>& r,
            long n)
      : o(options), link(udp), arm(a), reference(r), samples(n) {}

  const Options& o;
  rt::UdpLink& link;
  Arm<2, double> arm;
  sim::StepReference<2> reference;
  long samples;
  ArmState<2> x;
  Vec tau = Vec::Zero();
  sim::IntegralAccumulator<2, double> integrals;
  std::vector<unsigned char> flags;  // StateFlag bits per state
  long states = 0, unsent = 0, dropped = 0, delayed = 0, corrupted = 0, replayed = 0;
  long applied = 0, held = 0, late_commands = 0, duplicate_commands = 0, commands_for_faulted = 0;
  long bad[rt::kPacketChecks] = {};
  int without_command = 0;
  bool watchdog_stop = false, commanded = false;
  std::int64_t last_command = -1;
  unsigned long allocations_before = 0, allocations_after = 0;
  std::vector<PlantCycle> cycles;
  unsigned char packet[rt::kMaxPacketBytes], previous[rt::kMaxPacketBytes], buffer[rt::kMaxPacketBytes + 64];
  std::size_t previous_size = 0;

  static bool every(int n, long k, int phase) noexcept { return n > 0 && k > 0 && k % n == phase % n; }

  rt::Next operator()(const rt::Tick& t) noexcept {
    const long k = static_cast<long>(t.index);
    if (k == 0) allocations_before = g_allocations.load();
    // Periods this side never ran (its own overrun): their states were never sent, and the arm
    // moved on under the held torque.
    for (long j = k - t.skipped; j < k && j < samples; ++j) {
      flags[static_cast<std::size_t>(j)] = kDropped;
      ++states;
      ++unsent;
      ++held;
      if (commanded) ++without_command;
      advance(j);
    }
    if (k >= samples) {
      Nanoseconds unused = 0;
      receive_command(k, t.deadline, 0, unused);  // commands still waiting: counted, never applied
      // The end's sequence is the run's length: states 0 .. samples - 1 were sent (or counted
      // unsent). k can be past it when this side overran at the end, and those periods had no state.
      const std::size_t size = rt::encode_control(packet, PacketKind::End, kJoints,
                                                  static_cast<std::uint64_t>(samples), t.deadline);
      link.send(packet, size);
      allocations_after = g_allocations.load();
      return rt::Next::Stop;
    }
    if (k == samples - 1 && o.end_stall_ms > 0) {  // injected: state k goes out late, the end later
      const timespec stall{o.end_stall_ms / 1000, (o.end_stall_ms % 1000) * 1000000L};
      nanosleep(&stall, nullptr);
    }
    const std::size_t size = rt::encode_state(packet, static_cast<std::uint64_t>(k), t.deadline, x);
    unsigned char& flag = flags[static_cast<std::size_t>(k)];
    if (every(o.drop_every, k, 1)) {
      flag = kDropped;
      ++dropped;
    } else if (every(o.corrupt_every, k, 2)) {
      flag = kCorrupted;
      ++corrupted;
      send_corrupted(size, corrupted);
    } else if (every(o.delay_every, k, 3)) {
      flag = kDelayed;
      ++delayed;
    } else {
      link.send(packet, size);
      if (every(o.replay_every, k, 4) && previous_size) {
        flag = kReplayed;  // state k itself went out; then k - 1 again
        ++replayed;
        link.send(previous, previous_size);
      }
    }
    const Nanoseconds sent_at = rt::monotonic_now();
    ++states;
    std::memcpy(previous, packet, size);
    previous_size = size;
    // Command k until the torque deadline; a delayed state goes out after that, too late for it.
    Nanoseconds round_trip = -1;
    const bool got = receive_command(k, t.deadline + static_cast<Nanoseconds>(o.torque_deadline * kPeriod),
                                     sent_at, round_trip);
    if (flag & kDelayed) link.send(packet, size);  // after its window: the controller must not apply it
    if (got) {
      ++applied;
      without_command = 0;
      commanded = true;
      last_command = k;
    } else {
      ++held;
      if (commanded && ++without_command >= o.watchdog) {
        watchdog_stop = true;
        allocations_after = g_allocations.load();
        return rt::Next::Stop;
      }
    }
    if (cycles.size() < cycles.capacity()) cycles.push_back({k, t.woke - t.deadline, round_trip});
    advance(k);
    return rt::Next::Continue;
  }

  // Receives commands until command k is applied or `deadline` passes; every other one is
  // counted by what is wrong with it (bad, late, a duplicate, for a faulted state), never applied.
  bool receive_command(long k, Nanoseconds deadline, Nanoseconds sent_at, Nanoseconds& round_trip) noexcept {
    Vec command;
    for (;;) {
      long n;
      while ((n = link.receive(buffer, sizeof buffer)) >= 0) {
        rt::PacketHeader h;
        PacketCheck c = rt::decode_header(buffer, static_cast<std::size_t>(n), kJoints, h);
        if (c == PacketCheck::Ok && h.kind == PacketKind::Start) continue;
        if (c == PacketCheck::Ok) c = rt::decode_command_values(buffer, h, command);
        if (c != PacketCheck::Ok) {
          ++bad[static_cast<int>(c)];
          continue;
        }
        const auto j = static_cast<std::int64_t>(h.sequence);
        if (j > k || j >= samples) {
          ++bad[static_cast<int>(PacketCheck::WrongKind)];  // answers a state never sent
          continue;
        }
        unsigned char& f = flags[static_cast<std::size_t>(j)];
        if (f & kAnswered) {
          ++duplicate_commands;
          continue;
        }
        if (f & (kDropped | kCorrupted | kDelayed)) {
          ++commands_for_faulted;  // the controller used a state it never got whole and in time
          continue;
        }
        if (j < k) {
          ++late_commands;
          f |= kAnswered;
          continue;
        }
        round_trip = rt::monotonic_now() - sent_at;
        tau = command;
        f |= kApplied | kAnswered;
        return true;
      }
      if (!link.wait_until(deadline)) return false;
    }
  }

  // The zero-order hold of tau over [t_k, t_k+1), as sim.simulate: the same metric, the same
  // integrator and substeps.
  void advance(long k) noexcept {
    const double time = static_cast<double>(k) * kTs;
    integrals.update(time, reference.at(time).q - x.q, tau);
    for (int j = 0; j < 10; ++j) rk4_step(arm, x.q, x.qd, tau, kTs / 10);
  }

  // Damaged copies of the packet, one kind after another: each must be dropped as bad.
  void send_corrupted(std::size_t size, long which) noexcept {
    unsigned char copy[rt::kMaxPacketBytes + 8];
    std::memcpy(copy, packet, size);
    std::size_t n = size;
    const double nan = std::nan("");
    switch (which % 5) {
      case 0:
        n = size - 3;  // truncated
        break;
      case 1:
        copy[4] = 2;  // version 2
        break;
      case 2:
        std::memcpy(copy + rt::kHeaderBytes + 8, &nan, 8);  // q[1] NaN
        break;
      case 3:
        copy[0] = 'X';  // another format
        break;
      case 4:
        std::memset(copy + size, 0, 8);  // padded
        n = size + 8;
        break;
    }
    link.send(copy, n);
  }
};

Nanoseconds handshake_plant(const Options& o, rt::UdpLink& link) {
  unsigned char buf[rt::kMaxPacketBytes + 64];
  const Nanoseconds give_up = rt::monotonic_now() + 10 * rt::kNanosecondsPerSecond;
  while (rt::monotonic_now() < give_up) {
    const std::size_t size = rt::encode_control(buf, PacketKind::Hello, kJoints, 0, rt::monotonic_now());
    link.send(buf, size);
    if (!link.wait_until(rt::monotonic_now() + 20 * kPeriod)) continue;
    const long n = link.receive(buf, sizeof buf);
    rt::PacketHeader h;
    if (n >= 0 && rt::decode_header(buf, static_cast<std::size_t>(n), kJoints, h) == PacketCheck::Ok &&
        h.kind == PacketKind::Start)
      return h.stamp;
  }
  note(o, "plant", "no controller answered within 10 s; stopped");
  return 0;
}

int run_plant(const Options& o) {
  if (o.port == 0) usage_error("plant needs --port (the controller's)", nullptr);
  auto bound = rt::UdpLink::bind_loopback(0);
  if (!bound) {
    note(o, "plant", bound.error().message());
    return 1;
  }
  rt::UdpLink link = std::move(*bound);
  if (Status s = link.connect_to(o.port); !s) {
    note(o, "plant", s.error().message());
    return 1;
  }
  auto arm = pelican<double>();
  auto reference = sim::StepReference<2>::make(Vec::Zero(), o.target);
  if (!arm || !reference) return 1;
  const long samples = std::lround(o.seconds / kTs);
  PlantSide side(o, link, *arm, *reference, samples);
  side.flags.assign(static_cast<std::size_t>(samples) + 1, 0);
  side.cycles.reserve(static_cast<std::size_t>(samples) + 1);
  const Nanoseconds start = handshake_plant(o, link);
  if (start == 0) return kExitFault;
  const rt::LoopReport report = rt::run_periodic(loop_config(o, o.plant_priority, o.plant_cpu, start), side);
  report_setup(o, "plant", report);
  int status = 0;
  if (!report.ok()) {
    char line[Error::kCapacity + 32];
    std::snprintf(line, sizeof line, "loop fault: %s", report.fault.message());
    note(o, "plant", line);
    status = kExitFault;
  }
  if (side.watchdog_stop) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "watchdog: no command for %d periods (the last answered state %lld); stopped",
                  side.without_command, static_cast<long long>(side.last_command));
    note(o, "plant", line);
    status = kExitFault;
  }
  std::vector<Nanoseconds> latency, round_trip;
  for (const PlantCycle& c : side.cycles) {
    latency.push_back(c.latency);
    if (c.round_trip >= 0) round_trip.push_back(c.round_trip);
  }
  long bad_total = 0;
  for (long b : side.bad) bad_total += b;
  const Vec e = o.target - side.x.q;
  std::printf("{\"role\": \"plant\", ");
  print_setup(stdout, report);
  std::printf(
      ", \"samples\": %ld, \"states\": %ld, \"unsent\": %ld, \"dropped\": %ld, \"delayed\": %ld, "
      "\"corrupted\": %ld, \"replayed\": %ld, "
      "\"applied\": %ld, \"held\": %ld, \"late_commands\": %ld, \"duplicate_commands\": %ld, "
      "\"commands_for_faulted\": %ld, \"bad_commands\": %ld, \"watchdog_stop\": %s, \"allocations_in_loop\": "
      "%lu, "
      "\"itae\": [%.17g, %.17g], \"final_error\": [%.17g, %.17g], ",
      side.samples, side.states, side.unsent, side.dropped, side.delayed, side.corrupted, side.replayed,
      side.applied, side.held, side.late_commands, side.duplicate_commands, side.commands_for_faulted,
      bad_total, side.watchdog_stop ? "true" : "false", side.allocations_after - side.allocations_before,
      side.integrals.itae()[0], side.integrals.itae()[1], e[0], e[1]);
  print_stats(stdout, "latency_us", latency);
  std::printf(", ");
  print_stats(stdout, "round_trip_us", round_trip);
  std::printf("}\n");
  std::fflush(stdout);
  if (o.log) {
    if (std::FILE* f = std::fopen(o.log, "w")) {
      std::fprintf(f, "sequence,latency_ns,round_trip_ns\n");
      for (const PlantCycle& c : side.cycles)
        std::fprintf(f, "%lld,%lld,%lld\n", static_cast<long long>(c.sequence),
                     static_cast<long long>(c.latency), static_cast<long long>(c.round_trip));
      std::fclose(f);
    }
  }
  return status;
}

// The plant as a child process: this program again, in plant mode, with the plant's options.
pid_t spawn_plant(const Options& o, int port, char** argv) {
  char port_text[16], seconds[32], priority[8], cpu[8], deadline[32], watchdog[16], target[64];
  char drop[16], delay[16], corrupt[16], replay[16], overruns[16], stall[16];
  std::snprintf(port_text, sizeof port_text, "%d", port);
  std::snprintf(seconds, sizeof seconds, "%.17g", o.seconds);
  std::snprintf(priority, sizeof priority, "%d", o.plant_priority);
  std::snprintf(cpu, sizeof cpu, "%d", o.plant_cpu);
  std::snprintf(deadline, sizeof deadline, "%.17g", o.torque_deadline);
  std::snprintf(watchdog, sizeof watchdog, "%d", o.watchdog);
  std::snprintf(target, sizeof target, "%.17g,%.17g", o.target[0], o.target[1]);
  std::snprintf(drop, sizeof drop, "%d", o.drop_every);
  std::snprintf(delay, sizeof delay, "%d", o.delay_every);
  std::snprintf(corrupt, sizeof corrupt, "%d", o.corrupt_every);
  std::snprintf(replay, sizeof replay, "%d", o.replay_every);
  std::snprintf(overruns, sizeof overruns, "%d", o.max_overruns);
  std::snprintf(stall, sizeof stall, "%d", o.end_stall_ms);
  std::vector<char*> args = {argv[0],
                             const_cast<char*>("plant"),
                             const_cast<char*>("--port"),
                             port_text,
                             const_cast<char*>("--seconds"),
                             seconds,
                             const_cast<char*>("--plant-priority"),
                             priority,
                             const_cast<char*>("--plant-cpu"),
                             cpu,
                             const_cast<char*>("--torque-deadline"),
                             deadline,
                             const_cast<char*>("--watchdog"),
                             watchdog,
                             const_cast<char*>("--target"),
                             target,
                             const_cast<char*>("--drop-every"),
                             drop,
                             const_cast<char*>("--delay-every"),
                             delay,
                             const_cast<char*>("--corrupt-every"),
                             corrupt,
                             const_cast<char*>("--replay-every"),
                             replay};
  args.push_back(const_cast<char*>("--max-overruns"));
  args.push_back(overruns);
  args.push_back(const_cast<char*>("--end-stall-ms"));
  args.push_back(stall);
  if (!o.lock_memory) args.push_back(const_cast<char*>("--no-lock"));
  if (o.plant_log) {
    args.push_back(const_cast<char*>("--log"));
    args.push_back(const_cast<char*>(o.plant_log));
  }
  if (o.quiet) args.push_back(const_cast<char*>("--quiet"));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, args.data(), environ);
  if (rc != 0) {
    std::fprintf(stderr, "[control] posix_spawn(plant): %s\n", std::strerror(rc));
    return -1;
  }
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (std::strcmp(o.mode, "plant") == 0) return run_plant(o);
  auto bound = rt::UdpLink::bind_loopback(o.port);
  if (!bound) {
    note(o, "control", bound.error().message());
    return 1;
  }
  rt::UdpLink link = std::move(*bound);
  char line[64];
  std::snprintf(line, sizeof line, "listening on 127.0.0.1:%d", link.port());
  note(o, "control", line);
  pid_t plant = 0;
  if (std::strcmp(o.mode, "run") == 0) {
    plant = spawn_plant(o, link.port(), argv);
    if (plant < 0) return 1;
    std::snprintf(line, sizeof line, "plant pid %d", static_cast<int>(plant));
    note(o, "control", line);
  }
  return run_control(o, link, plant);
}
