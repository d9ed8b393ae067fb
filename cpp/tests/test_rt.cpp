// The realtime loop (rt/periodic_loop.hpp) and the wire format (rt/wire.hpp): the time
// arithmetic, clock_nanosleep's EINTR handling, the overrun policy, no allocation inside the
// loop, and every bad packet named by its check. Timings are printed by the Python tests, never
// asserted here: these checks hold on any machine, loaded or not.
#include <doctest/doctest.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <fuzzyarm/rt/periodic_loop.hpp>
#include <fuzzyarm/rt/udp_link.hpp>
#include <fuzzyarm/rt/wire.hpp>
#include <limits>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using namespace fuzzyarm::rt;

namespace {

// A loop config that needs no privileges: SCHED_OTHER, no memory lock.
LoopConfig unprivileged() {
  LoopConfig c;
  c.priority = 0;
  c.lock_memory = false;
  c.heap_prefault = 0;
  return c;
}

void spin_for(Nanoseconds ns) {
  const Nanoseconds end = monotonic_now() + ns;
  while (monotonic_now() < end) {}
}

std::atomic<int> g_signals{0};
void count_signal(int) {
  g_signals.fetch_add(1);
}

}  // namespace

TEST_CASE("rt: nanoseconds and timespec convert both ways, negative times too") {
  for (Nanoseconds ns : {Nanoseconds(0), Nanoseconds(1), Nanoseconds(999999999), Nanoseconds(1000000000),
                         Nanoseconds(123456789012345), Nanoseconds(-1), Nanoseconds(-1500000000)}) {
    const timespec t = to_timespec(ns);
    CHECK(t.tv_nsec >= 0);
    CHECK(t.tv_nsec < 1000000000);
    CHECK(to_nanoseconds(t) == ns);
  }
}

TEST_CASE("rt: sleep_until a past deadline returns at once; a signal does not end the sleep early") {
  CHECK(sleep_until(monotonic_now() - 1000000) == 0);
  // A handler without SA_RESTART: clock_nanosleep returns EINTR, and sleep_until sleeps again
  // to the same absolute deadline.
  struct sigaction action {};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  struct sigaction previous {};
  REQUIRE(sigaction(SIGUSR1, &action, &previous) == 0);
  struct Sleeper {
    Nanoseconds deadline = 0, woke = 0;
    int rc = -1;
  } sleeper;
  sleeper.deadline = monotonic_now() + 60000000;  // 60 ms
  pthread_t thread;
  REQUIRE(pthread_create(
              &thread, nullptr,
              [](void* arg) -> void* {
                auto& s = *static_cast<Sleeper*>(arg);
                s.rc = sleep_until(s.deadline);
                s.woke = monotonic_now();
                return nullptr;
              },
              &sleeper) == 0);
  const int before = g_signals.load();
  for (int i = 0; i < 3; ++i) {
    sleep_until(monotonic_now() + 10000000);
    pthread_kill(thread, SIGUSR1);
  }
  pthread_join(thread, nullptr);
  sigaction(SIGUSR1, &previous, nullptr);
  CHECK(g_signals.load() - before == 3);
  CHECK(sleeper.rc == 0);
  CHECK(sleeper.woke >= sleeper.deadline);
}

TEST_CASE("rt: the loop runs each period once, in order, and allocates nothing inside") {
  struct Body {
    int runs = 0;
    std::int64_t last_index = -1;
    bool ordered = true;
    std::size_t allocations_at_start = 0, allocations_at_end = 0;
    Next operator()(const Tick& t) noexcept {
      if (runs == 0) allocations_at_start = fuzzyarm_test::allocation_count();
      ordered &= t.index > last_index && t.woke >= t.deadline;
      last_index = t.index;
      ++runs;
      if (runs == 100) {
        allocations_at_end = fuzzyarm_test::allocation_count();
        return Next::Stop;
      }
      return Next::Continue;
    }
  } body;
  LoopConfig c = unprivileged();
  c.max_overruns_in_row = 1000000;  // a loaded test machine may overrun: counted, not a fault here
  const LoopReport r = run_periodic(c, body);
  CHECK(r.ok());
  CHECK(body.runs == 100);
  CHECK(r.cycles == 100);
  CHECK(body.ordered);
  CHECK(body.last_index == 99 + r.skipped_periods);  // every index is run or skipped, none twice
  CHECK(body.allocations_at_end == body.allocations_at_start);
  CHECK(!r.setup.fifo);
  CHECK(!r.setup.fell_back());  // SCHED_OTHER was asked for: nothing fell back
  CHECK(std::strcmp(r.setup.policy_name(), "SCHED_OTHER") == 0);
}

TEST_CASE("rt: an overrun skips the deadlines that passed, and too many in a row are a fault") {
  SUBCASE("one overrun of 2.5 periods skips at least 2 periods, which are never run") {
    struct Body {
      std::int64_t indices[8] = {};
      int runs = 0;
      Next operator()(const Tick& t) noexcept {
        indices[runs++] = t.index;
        if (runs == 2) spin_for(2500000);
        return runs == 5 ? Next::Stop : Next::Continue;
      }
    } body;
    LoopConfig c = unprivileged();
    c.max_overruns_in_row = 1000000;
    const LoopReport r = run_periodic(c, body);
    CHECK(r.ok());
    CHECK(r.overruns >= 1);
    CHECK(r.skipped_periods >= 2);
    CHECK(body.indices[2] - body.indices[1] >= 3);  // after the overrun, two indices at least are gone
  }
  SUBCASE("a body that always overruns stops the loop at max_overruns_in_row") {
    struct Body {
      int runs = 0;
      Next operator()(const Tick&) noexcept {
        ++runs;
        spin_for(1500000);
        return runs > 100 ? Next::Stop : Next::Continue;
      }
    } body;
    LoopConfig c = unprivileged();
    c.max_overruns_in_row = 3;
    const LoopReport r = run_periodic(c, body);
    CHECK(!r.ok());
    CHECK(r.overrun_fault);
    CHECK(body.runs == 3);
    CHECK(r.max_overruns_in_row == 3);
    CHECK(std::strstr(r.fault.message(), "3 overruns in a row") != nullptr);
  }
}

TEST_CASE("rt: a bad loop configuration is refused with the field named") {
  struct Body {
    Next operator()(const Tick&) noexcept { return Next::Stop; }
  } body;
  LoopConfig c = unprivileged();
  c.priority = 120;
  LoopReport r = run_periodic(c, body);
  CHECK(std::strstr(r.fault.message(), "priority must be in [0, 99]") != nullptr);
  CHECK(r.cycles == 0);
  c = unprivileged();
  c.period = 100;
  CHECK(std::strstr(validate(c).error().message(), "period must be in") != nullptr);
  c = unprivileged();
  c.stack_prefault = c.stack_size;
  CHECK(std::strstr(validate(c).error().message(), "stack_prefault") != nullptr);
  c = unprivileged();
  c.max_overruns_in_row = 0;
  CHECK(std::strstr(validate(c).error().message(), "max_overruns_in_row") != nullptr);
}

TEST_CASE("wire: a state and a command go through the format unchanged") {
  unsigned char buf[kMaxPacketBytes];
  ArmState<2> x;
  x.q = Eigen::Vector2d(0.25, -1.0 / 3);
  x.qd = Eigen::Vector2d(1e-300, -7.5);
  const std::size_t n = encode_state(buf, 123456789012ULL, -42, x);
  CHECK(n == 24 + 16 * 2);
  CHECK(std::memcmp(buf, "FZRT", 4) == 0);
  PacketHeader h;
  REQUIRE(decode_header(buf, n, 2, h) == PacketCheck::Ok);
  CHECK(h.kind == PacketKind::State);
  CHECK(h.sequence == 123456789012ULL);
  CHECK(h.stamp == -42);
  ArmState<2> y;
  REQUIRE(decode_state_values(buf, h, y) == PacketCheck::Ok);
  CHECK(y.q == x.q);
  CHECK(y.qd == x.qd);

  const Eigen::Vector2d tau(12.5, -0.125);
  const std::size_t m = encode_command(buf, 7, 99, tau);
  CHECK(m == 24 + 8 * 2);
  REQUIRE(decode_header(buf, m, 2, h) == PacketCheck::Ok);
  Eigen::Vector2d back;
  REQUIRE(decode_command_values(buf, h, back) == PacketCheck::Ok);
  CHECK(back == tau);
  CHECK(h.sequence == 7);
  // A command is not a state.
  CHECK(decode_state_values(buf, h, y) == PacketCheck::WrongKind);
}

TEST_CASE("wire: every damaged packet is named by what is wrong with it") {
  unsigned char good[kMaxPacketBytes + 8];
  ArmState<2> x;
  x.q = Eigen::Vector2d(0.1, 0.2);
  x.qd = Eigen::Vector2d(0.3, 0.4);
  const std::size_t n = encode_state(good, 5, 6, x);
  auto check = [&](auto damage, std::size_t size) {
    unsigned char b[kMaxPacketBytes + 8];
    std::memcpy(b, good, sizeof b);
    damage(b);
    PacketHeader h;
    PacketCheck c = decode_header(b, size, 2, h);
    ArmState<2> y;
    if (c == PacketCheck::Ok) c = decode_state_values(b, h, y);
    return c;
  };
  auto none = [](unsigned char*) {};
  CHECK(check(none, n) == PacketCheck::Ok);
  CHECK(check(none, n - 1) == PacketCheck::WrongSize);
  CHECK(check(none, n + 8) == PacketCheck::WrongSize);
  CHECK(check(none, 10) == PacketCheck::WrongSize);
  CHECK(check([](unsigned char* b) { b[0] = 'X'; }, n) == PacketCheck::WrongMagic);
  CHECK(check([](unsigned char* b) { b[4] = 2; }, n) == PacketCheck::WrongVersion);
  CHECK(check([](unsigned char* b) { b[6] = 9; }, n) == PacketCheck::WrongKind);
  CHECK(check([](unsigned char* b) { b[7] = 3; }, n) == PacketCheck::WrongJoints);
  const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  for (double bad : values)
    for (int field = 0; field < 4; ++field)
      CHECK(check([&](unsigned char* b) { std::memcpy(b + kHeaderBytes + 8 * field, &bad, 8); }, n) ==
            PacketCheck::NonFinite);
  CHECK(std::strcmp(to_string(PacketCheck::NonFinite), "non-finite value") == 0);
}

TEST_CASE("udp: two loopback links exchange a datagram; an oversized one shows its real size") {
  auto a = UdpLink::bind_loopback(0);
  auto b = UdpLink::bind_loopback(0);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->port() > 0);
  REQUIRE(a->connect_to(b->port()).ok());
  unsigned char out[64] = {1, 2, 3}, in[16];
  REQUIRE(a->send(out, 40));
  REQUIRE(b->wait_until(monotonic_now() + 1000000000));
  int from = 0;
  CHECK(b->receive(in, sizeof in, &from) == 40);  // MSG_TRUNC: 40, though only 16 were kept
  CHECK(from == a->port());
  CHECK(in[2] == 3);
  CHECK(b->receive(in, sizeof in) == -1);  // nothing more waits
  CHECK(!b->wait_until(monotonic_now() + 1000000));
  CHECK(std::strstr(UdpLink::bind_loopback(70000).error().message(), "port must be in") != nullptr);
}
