// Host reference of the firmware example (app.cpp): the same test vectors through the owning
// host containers (fuzzy::System<Fixed> compiled from the built-in specs, FuzzyPDGravity<2, float>
// with its default System<float>), printed in the same line format.
//   host_reference                 print the reference lines
//   host_reference --headers DIR   write the generated headers the firmware includes into DIR
#include <cstdio>
#include <cstring>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/fuzzy/basis_header.hpp>
#include <fuzzyarm/fuzzy/header_writer.hpp>
#include <fuzzyarm/model/integrator.hpp>
#include <fuzzyarm/model/models.hpp>
#include <string>
#include <vector>

#include "generated/ur5_model.hpp"
#include "vectors.hpp"

namespace {
struct Stdout {
  void operator()(const char* s, int n) const { std::fwrite(s, 1, static_cast<std::size_t>(n), stdout); }
};
fw::Printer<Stdout> out{};
using fuzzyarm::fuzzy::Fixed;

std::uint32_t bits(float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

bool write_text(const std::string& text, const std::string& dir, const std::string& ident) {
  const std::string path = dir + "/" + ident + ".hpp";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  return std::fclose(f) == 0 && ok;
}
template <class S>
bool write_header(const fuzzyarm::fuzzy::System<S>& sys, const std::string& dir, const std::string& ident) {
  return write_text(fuzzyarm::fuzzy::header_source(sys, ident), dir, ident);
}

// The basis expansion the firmware runs (basis_fixed.hpp): 3 inputs (the test vectors' e, de, s),
// 5 x 4 x 6 sets, 2 outputs, consequents k/8 N m (exact in Q16.16) from an integer formula.
fuzzyarm::Result<fuzzyarm::fuzzy::BasisExpansion<Fixed>> firmware_basis() {
  const fuzzyarm::fuzzy::BasisAxis axes[3] = {{-1.0, 1.0, 5}, {-1.0, 1.0, 4}, {-1.25, 1.25, 6}};
  auto b = fuzzyarm::fuzzy::BasisExpansion<Fixed>::make(axes, 3, 2);
  if (!b) return b.error();
  std::vector<double> theta(static_cast<std::size_t>(2 * b->num_rules()));
  for (std::size_t i = 0; i < theta.size(); ++i)
    theta[i] = static_cast<double>(static_cast<int>(i * 37 % 41) - 20) / 8.0;
  if (auto s = b->set_theta(theta.data(), static_cast<long>(theta.size())); !s) return s.error();
  return b;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace fuzzyarm;
  const auto pd49 = fuzzy::pd_rule_base<Fixed>(fuzzy::BuiltinOptions{});
  const auto pd7 = fuzzy::single_input_rule_base<Fixed>(fuzzy::BuiltinOptions{});
  const auto pd7f = fuzzy::single_input_rule_base<float>(fuzzy::BuiltinOptions{});
  const auto basis = firmware_basis();
  if (!pd49 || !pd7 || !pd7f || !basis) {
    std::fprintf(stderr, "fuzzy system error\n");
    return 1;
  }
  if (argc == 3 && std::strcmp(argv[1], "--headers") == 0) {
    const bool ok = write_header(*pd49, argv[2], "pd49_fixed") && write_header(*pd7, argv[2], "pd7_fixed") &&
                    write_header(*pd7f, argv[2], "pd7_float") &&
                    write_text(fuzzy::basis_header_source(*basis, "basis_fixed"), argv[2], "basis_fixed");
    if (!ok) std::fprintf(stderr, "cannot write headers into %s\n", argv[2]);
    return ok ? 0 : 1;
  }
  out.str("fuzzyarm firmware\n");
  for (int k = 0; k < fw::kFuzzyVectors; ++k) {
    std::int32_t e, de, s;
    fw::fuzzy_inputs(k, &e, &de, &s);
    const Fixed in49[2] = {Fixed::from_raw(e), Fixed::from_raw(de)};
    Fixed y49{}, y7{};
    const auto r49 = pd49->evaluate(in49, &y49);
    const Fixed in7[1] = {Fixed::from_raw(s)};
    const auto r7 = pd7->evaluate(in7, &y7);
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
  for (int k = 0; k < fw::kFuzzyVectors; ++k) {
    std::int32_t e, de, s;
    fw::fuzzy_inputs(k, &e, &de, &s);
    const Fixed x[3] = {Fixed::from_raw(e), Fixed::from_raw(de), Fixed::from_raw(s)};
    Fixed y[2];
    std::int32_t rule[fuzzy::kMaxBasisFiring];
    Fixed zeta[fuzzy::kMaxBasisFiring];
    basis->evaluate(x, y);
    out.str("basis");
    out.i32(k);
    out.i32(y[0].raw);
    out.i32(y[1].raw);
    out.i32(basis->activations(x, rule, zeta));
    out.end();
  }
  using Vec = Eigen::Vector2f;
  auto arm = pelican<float>();
  auto c = FuzzyPDGravity<2, float>::create(*arm, FuzzyPDGravity<2, float>::defaults_for(*arm));
  if (!arm || !c) {
    std::fprintf(stderr, "controller error\n");
    return 1;
  }
  ArmState<2, float> x;
  JointReference<2, float> r;
  r.q = Vec(fw::kQ1Target, fw::kQ2Target);
  Vec q = Vec::Zero(), qd = Vec::Zero();
  for (int k = 0; k < fw::kControlSteps; ++k) {
    x.q = q;
    x.qd = qd;
    const Vec tau = c->update(x, r);
    for (int j = 0; j < fw::kSubsteps; ++j) rk4_step(*arm, q, qd, tau, fw::kSubstep);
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
  // The URDF arm (app.cpp run_urdf_controller): the UR5 from its generated model header.
  using Vec6 = Eigen::Matrix<float, 6, 1>;
  auto ur5 = fuzzyarm_generated::ur5_model::make<float>();
  if (!ur5) return std::fprintf(stderr, "ur5 model: %s\n", ur5.error().message()), 1;
  auto c6 = FuzzyPDGravity<6, float>::create(*ur5, FuzzyPDGravity<6, float>::defaults_for(*ur5));
  if (!c6) return std::fprintf(stderr, "ur5 controller: %s\n", c6.error().message()), 1;
  Vec6 q6, qd6 = Vec6::Zero();
  JointReference<6, float> r6;
  for (int i = 0; i < 6; ++i) q6[i] = fw::kUr5Start[i], r6.q[i] = fw::kUr5Start[i] + fw::kUr5Step[i];
  ArmState<6, float> x6;
  for (int k = 0; k < fw::kControlSteps; ++k) {
    x6.q = q6;
    x6.qd = qd6;
    const Vec6 tau = c6->update(x6, r6);
    for (int j = 0; j < fw::kSubsteps; ++j) rk4_step(*ur5, q6, qd6, tau, fw::kSubstep);
    if (k % fw::kControlPrintEvery == 0 || k == fw::kControlSteps - 1) {
      out.str("ur5");
      out.i32(k);
      for (int i = 0; i < 6; ++i) out.hex32(bits(tau[i]));
      for (int i = 0; i < 6; ++i) out.hex32(bits(q6[i]));
      out.i32(c6->status().fault ? 1 : 0);
      out.end();
    }
  }
  out.str("done\n");
  return 0;
}
