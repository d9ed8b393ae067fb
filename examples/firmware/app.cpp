// Firmware example: fuzzyarm on a Cortex-M, heap-free, results over semihosting.
//   (a) the 49-rule and 7-rule fuzzy systems in Q16.16 fixed point, from generated headers
//       (fuzzyarm::fuzzy::header_source) evaluated through the non-owning SystemView;
//       and a fuzzy basis-function expansion (eqs. 27-28) in Q16.16 from its generated header
//       (fuzzyarm::fuzzy::basis_header_source), evaluated through the non-owning BasisView;
//   (b) FWARE_CONTROLLER (hard-float builds): FuzzyPDGravity in float on the Pelican against the
//       float plant (rk4_step), 200 steps of 1 ms; and the same on a 6-joint URDF arm, the UR5,
//       from its generated model header (ur5_model.hpp: fuzzyarm.models.to_header; no URDF
//       parser on the target).
// The host program host_reference.cpp prints the same lines from the owning host containers;
// tests/test_embedded.py compares them.
#include <cstdint>
#include <cstring>

#include "basis_fixed.hpp"
#include "pd49_fixed.hpp"
#include "pd7_fixed.hpp"
#include "vectors.hpp"
#if FWARE_CONTROLLER
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>

#include "pd7_float.hpp"
#include "ur5_model.hpp"
#endif

namespace {

extern "C" int fw_write(const char* s, int n);  // startup.c: semihosting SYS_WRITE to the host console
struct Semihost {
  void operator()(const char* s, int n) const noexcept { (void)fw_write(s, n); }
};
fw::Printer<Semihost> out{};

using fuzzyarm::fuzzy::Fixed;

// ---- stack high-water mark of one call: paint the free stack, call, find the deepest write.
extern "C" std::uint32_t _ebss;
constexpr std::uint8_t kPaint = 0xA5;
__attribute__((noinline)) void paint_stack() {
  std::uint8_t* sp = static_cast<std::uint8_t*>(__builtin_frame_address(0));
  for (volatile std::uint8_t* p = reinterpret_cast<std::uint8_t*>(&_ebss) + 16; p < sp - 64; ++p) *p = kPaint;
}
std::uintptr_t deepest_write() {
  const std::uint8_t* p = reinterpret_cast<const std::uint8_t*>(&_ebss) + 16;
  while (*p == kPaint) ++p;
  return reinterpret_cast<std::uintptr_t>(p);
}
inline std::uintptr_t stack_pointer() {
  std::uintptr_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}
template <class F>
std::int32_t stack_bytes(F&& call) {
  paint_stack();
  const std::uintptr_t sp = stack_pointer();
  call();
  return static_cast<std::int32_t>(sp - deepest_write());
}

__attribute__((noinline)) fuzzyarm::fuzzy::EvalReport eval49(const Fixed* in, Fixed* y) {
  return fuzzyarm_generated::pd49_fixed::view.evaluate(in, y);
}
__attribute__((noinline)) fuzzyarm::fuzzy::EvalReport eval7(const Fixed* in, Fixed* y) {
  return fuzzyarm_generated::pd7_fixed::view.evaluate(in, y);
}

__attribute__((noinline)) int eval_basis(const Fixed* in, Fixed* y) {
  namespace fz = fuzzyarm::fuzzy;
  fz::basis_evaluate(fuzzyarm_generated::basis_fixed::view, in, y);
  std::int32_t rule[fz::kMaxBasisFiring];
  Fixed zeta[fz::kMaxBasisFiring];
  return fz::basis_activations(fuzzyarm_generated::basis_fixed::view, in, rule, zeta);
}

void run_basis() {
  for (int k = 0; k < fw::kFuzzyVectors; ++k) {
    std::int32_t e, de, s;
    fw::fuzzy_inputs(k, &e, &de, &s);
    const Fixed in[3] = {Fixed::from_raw(e), Fixed::from_raw(de), Fixed::from_raw(s)};
    Fixed y[2];
    const int fired = eval_basis(in, y);
    out.str("basis");
    out.i32(k);
    out.i32(y[0].raw);
    out.i32(y[1].raw);
    out.i32(fired);
    out.end();
  }
  const Fixed in[3] = {Fixed::from_raw(30000), Fixed::from_raw(-12000), Fixed::from_raw(5000)};
  Fixed y[2];
  out.str("stack basis_evaluate");
  out.i32(stack_bytes([&] { eval_basis(in, y); }));
  out.end();
}

void run_fuzzy() {
  for (int k = 0; k < fw::kFuzzyVectors; ++k) {
    std::int32_t e, de, s;
    fw::fuzzy_inputs(k, &e, &de, &s);
    const Fixed in49[2] = {Fixed::from_raw(e), Fixed::from_raw(de)};
    Fixed y49{}, y7{};
    const auto r49 = eval49(in49, &y49);
    const Fixed in7[1] = {Fixed::from_raw(s)};
    const auto r7 = eval7(in7, &y7);
    out.str("fz49");
    out.i32(k);
    out.i32(e);
    out.i32(de);
    out.i32(y49.raw);
    out.i32(r49.rules_fired);
    out.i32(r49.inputs_clamped);
    out.end();
    out.str("fz7");
    out.i32(k);
    out.i32(s);
    out.i32(y7.raw);
    out.i32(r7.rules_fired);
    out.i32(r7.inputs_clamped);
    out.end();
  }
  Fixed y{};
  const Fixed in49[2] = {Fixed::from_raw(30000), Fixed::from_raw(-12000)};
  out.str("stack fuzzy49_evaluate");
  out.i32(stack_bytes([&] { eval49(in49, &y); }));
  out.end();
}

#if FWARE_CONTROLLER
std::uint32_t bits(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

using View = fuzzyarm::fuzzy::SystemView<float>;
using Controller = fuzzyarm::FuzzyPDGravity<2, float, View>;
using Vec = Eigen::Vector2f;

__attribute__((noinline)) Vec control_step(Controller& c, const fuzzyarm::ArmState<2, float>& x,
                                           const fuzzyarm::JointReference<2, float>& r) {
  return c.update(x, r);
}

int run_controller() {
  auto arm = fuzzyarm::pelican<float>();
  if (!arm) {
    out.str("error model ");
    out.str(arm.error().message());
    out.end();
    return 1;
  }
  auto c = Controller::create(*arm, Controller::defaults_for(*arm), fuzzyarm_generated::pd7_float::view);
  if (!c) {
    out.str("error controller ");
    out.str(c.error().message());
    out.end();
    return 1;
  }
  fuzzyarm::ArmState<2, float> x;
  fuzzyarm::JointReference<2, float> r;
  r.q = Vec(fw::kQ1Target, fw::kQ2Target);
  Vec q = Vec::Zero(), qd = Vec::Zero();
  Controller probe = *c;  // same state as c: measured on a copy so the run is not disturbed
  x.q = q;
  x.qd = qd;
  out.str("stack control_step");
  out.i32(stack_bytes([&] { control_step(probe, x, r); }));
  out.end();
  for (int k = 0; k < fw::kControlSteps; ++k) {
    x.q = q;
    x.qd = qd;
    const Vec tau = control_step(*c, x, r);
    for (int j = 0; j < fw::kSubsteps; ++j) fuzzyarm::rk4_step(*arm, q, qd, tau, fw::kSubstep);
    if (k % fw::kControlPrintEvery == 0 || k == fw::kControlSteps - 1) {
      out.str("ctl");
      out.i32(k);
      out.hex32(bits(tau[0]));
      out.hex32(bits(tau[1]));
      out.hex32(bits(q[0]));
      out.hex32(bits(q[1]));
      out.hex32(bits(qd[0]));
      out.hex32(bits(qd[1]));
      out.hex32(bits(c->fuzzy_torque()[0]));
      out.hex32(bits(c->fuzzy_torque()[1]));
      out.i32(c->status().fault ? 1 : 0);
      out.end();
    }
  }
  return 0;
}

using Controller6 = fuzzyarm::FuzzyPDGravity<6, float, View>;
using Vec6 = Eigen::Matrix<float, 6, 1>;

__attribute__((noinline)) Vec6 control_step6(Controller6& c, const fuzzyarm::ArmState<6, float>& x,
                                             const fuzzyarm::JointReference<6, float>& r) {
  return c.update(x, r);
}

int run_urdf_controller() {
  auto arm = fuzzyarm_generated::ur5_model::make<float>();
  if (!arm) {
    out.str("error ur5 model ");
    out.str(arm.error().message());
    out.end();
    return 1;
  }
  auto c = Controller6::create(*arm, Controller6::defaults_for(*arm), fuzzyarm_generated::pd7_float::view);
  if (!c) {
    out.str("error ur5 controller ");
    out.str(c.error().message());
    out.end();
    return 1;
  }
  Vec6 q, qd = Vec6::Zero();
  fuzzyarm::JointReference<6, float> r;
  for (int i = 0; i < 6; ++i) q[i] = fw::kUr5Start[i], r.q[i] = fw::kUr5Start[i] + fw::kUr5Step[i];
  fuzzyarm::ArmState<6, float> x;
  x.q = q;
  x.qd = qd;
  Controller6 probe = *c;
  out.str("stack control_step ur5");
  out.i32(stack_bytes([&] { control_step6(probe, x, r); }));
  out.end();
  for (int k = 0; k < fw::kControlSteps; ++k) {
    x.q = q;
    x.qd = qd;
    const Vec6 tau = control_step6(*c, x, r);
    for (int j = 0; j < fw::kSubsteps; ++j) fuzzyarm::rk4_step(*arm, q, qd, tau, fw::kSubstep);
    if (k % fw::kControlPrintEvery == 0 || k == fw::kControlSteps - 1) {
      out.str("ur5");
      out.i32(k);
      for (int i = 0; i < 6; ++i) out.hex32(bits(tau[i]));
      for (int i = 0; i < 6; ++i) out.hex32(bits(q[i]));
      out.i32(c->status().fault ? 1 : 0);
      out.end();
    }
  }
  return 0;
}
#endif

}  // namespace

int main() {
  out.str("fuzzyarm firmware\n");
  run_fuzzy();
  run_basis();
  int rc = 0;
#if FWARE_CONTROLLER
  rc = run_controller();
  if (rc == 0) rc = run_urdf_controller();
#endif
  out.str(rc == 0 ? "done\n" : "failed\n");
  return rc;
}
