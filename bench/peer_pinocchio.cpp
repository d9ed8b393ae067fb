// fuzzyarm-bench-pinocchio: our rigid-body dynamics against Pinocchio's RNEA, CRBA, ABA, non-
// linear effects and generalized gravity on the same arms (our forward dynamics both by LDLT of
// CRBA, what Arm uses, and by our articulated-body algorithm, aba.hpp): the PUMA 560, the Pelican, and the
// UR5 and Franka Panda of example-robot-data (bench/generated/*.hpp, written by fuzzyarm.models.to_header
// from the shipped URDFs; tests/test_model_header.py checks they are current). Pinocchio's model is built
// here from our joint chain, the shape both hold: joint i placed on joint i-1 (joint_placement), turning
// about or sliding along its z axis, its body inertia in that frame (joint_inertia).
// tests/test_model_from_urdf.py checks the same arms against Pinocchio's own URDF parser. Results are
// compared on every state before anything is timed.
//
//   fuzzyarm-bench-pinocchio [--smoke]
//
// Pinocchio is used header-only (its templates are compiled into this executable).
#include "bench_common.hpp"

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fuzzyarm/model/aba.hpp"
#include "fuzzyarm/model/models.hpp"
#include "generated/panda.hpp"
#include "generated/ur5.hpp"

namespace fb = fuzzyarm_bench;
namespace pin = pinocchio;

namespace {

template <int N>
pin::Model pinocchio_model(const fuzzyarm::Arm<N, double>& arm) {
  pin::Model model;
  model.gravity.linear(arm.gravity_vector());
  pin::JointIndex parent = 0;
  for (int i = 0; i < N; ++i) {
    const auto& p = arm.joint_placement(i);
    const auto& body = arm.joint_inertia(i);
    const std::string name = "joint" + std::to_string(i + 1);
    const pin::SE3 placement(p.rotation, p.translation);
    const pin::JointIndex jid = arm.joint_type(i) == fuzzyarm::JointType::Revolute
                                    ? model.addJoint(parent, pin::JointModelRZ(), placement, name)
                                    : model.addJoint(parent, pin::JointModelPZ(), placement, name);
    model.appendBodyToJoint(jid, pin::Inertia(body.mass, body.com, body.inertia), pin::SE3::Identity());
    parent = jid;
  }
  return model;
}

struct Row {
  const char* what;
  double worst_rel;
  double ours_ns, theirs_ns;
};

template <int N>
bool compare(const fuzzyarm::Arm<N, double>& with_friction, const char* arm_name, long calls, int repeats) {
  using V = Eigen::Matrix<double, N, 1>;
  // Pinocchio's algorithms have no joint friction (the Panda's URDF gives 0.003 N m s/rad).
  const fuzzyarm::Arm<N, double> arm = with_friction.with_friction({}).value();
  const pin::Model model = pinocchio_model(arm);
  pin::Data data(model);
  constexpr int kStates = 1024;
  std::vector<V> q(kStates), qd(kStates), qdd(kStates);
  fb::Rng rng(3);
  for (int k = 0; k < kStates; ++k)
    for (int i = 0; i < N; ++i) {
      q[k][i] = rng.uniform(-M_PI, M_PI);
      qd[k][i] = rng.uniform(-4, 4);
      qdd[k][i] = rng.uniform(-15, 15);
    }
  auto rel = [](const auto& a, const auto& b) { return (a - b).norm() / std::fmax(b.norm(), 1e-12); };
  auto sym = [](Eigen::MatrixXd m) {
    m.template triangularView<Eigen::StrictlyLower>() = m.transpose();  // crba fills the upper triangle only
    return m;
  };
  std::vector<Row> rows;
  volatile double sink = 0;
  auto add = [&](const char* what, auto ours, auto theirs, auto diff) {
    double worst = 0;
    for (int k = 0; k < kStates; ++k) worst = std::fmax(worst, diff(k));
    const double a = fb::median_ns_per_call(
        [&](long i) { sink = sink + ours(static_cast<int>(i & (kStates - 1))); }, calls, repeats);
    const double b = fb::median_ns_per_call(
        [&](long i) { sink = sink + theirs(static_cast<int>(i & (kStates - 1))); }, calls, repeats);
    rows.push_back({what, worst, a, b});
  };
  add(
      "rnea (inverse dynamics)", [&](int k) { return arm.inverse_dynamics(q[k], qd[k], qdd[k])[0]; },
      [&](int k) { return pin::rnea(model, data, q[k], qd[k], qdd[k])[0]; },
      [&](int k) {
        return rel(arm.inverse_dynamics(q[k], qd[k], qdd[k]), V(pin::rnea(model, data, q[k], qd[k], qdd[k])));
      });
  add(
      "crba (mass matrix)", [&](int k) { return arm.mass_matrix(q[k])(0, 0); },
      [&](int k) { return pin::crba(model, data, q[k])(0, 0); },
      [&](int k) { return rel(Eigen::MatrixXd(arm.mass_matrix(q[k])), sym(pin::crba(model, data, q[k]))); });
  add(
      "nle (N(q, qd))", [&](int k) { return arm.nonlinear_effects(q[k], qd[k])[0]; },
      [&](int k) { return pin::nonLinearEffects(model, data, q[k], qd[k])[0]; },
      [&](int k) {
        return rel(arm.nonlinear_effects(q[k], qd[k]), V(pin::nonLinearEffects(model, data, q[k], qd[k])));
      });
  add(
      "gravity (G(q))", [&](int k) { return arm.gravity(q[k])[0]; },
      [&](int k) { return pin::computeGeneralizedGravity(model, data, q[k])[0]; },
      [&](int k) { return rel(arm.gravity(q[k]), V(pin::computeGeneralizedGravity(model, data, q[k]))); });
  // Forward dynamics two ways, each against Pinocchio's ABA: Arm::forward_dynamics (LDLT of CRBA,
  // what the simulator calls) and our articulated-body algorithm (aba.hpp). qdd[k] is the torque.
  add(
      "fd (forward dynamics, fuzzyarm by LDLT)",
      [&](int k) { return arm.forward_dynamics(q[k], qd[k], qdd[k])[0]; },
      [&](int k) { return pin::aba(model, data, q[k], qd[k], qdd[k])[0]; },
      [&](int k) {
        return rel(arm.forward_dynamics(q[k], qd[k], qdd[k]), V(pin::aba(model, data, q[k], qd[k], qdd[k])));
      });
  auto our_aba = [&](int k) {
    fuzzyarm::ChainData<N, double> d;
    fuzzyarm::forward_kinematics(arm.chain(), q[k], d);
    return V(fuzzyarm::aba(arm.chain(), d, qd[k], qdd[k]));
  };
  add(
      "aba (forward dynamics, fuzzyarm by articulated bodies)", [&](int k) { return our_aba(k)[0]; },
      [&](int k) { return pin::aba(model, data, q[k], qd[k], qdd[k])[0]; },
      [&](int k) { return rel(our_aba(k), V(pin::aba(model, data, q[k], qd[k], qdd[k]))); });
  bool ok = true;
  const char* path = arm.is_closed_form() ? "closed form" : "recursive";
  for (const Row& r : rows) {
    const bool agree = r.worst_rel <= 1e-9;
    ok = ok && agree;
    std::printf("peer pinocchio %s (%s) %s: max rel diff %.3g over %d states (%s)\n", arm_name, path, r.what,
                r.worst_rel, kStates, agree ? "agree" : "DISAGREE");
    std::printf(
        "peer pinocchio %s (%s) %s: fuzzyarm %.1f ns, pinocchio %.1f ns, fuzzyarm/pinocchio %.2fx (thread "
        "CPU time, median of %d)\n",
        arm_name, path, r.what, r.ours_ns, r.theirs_ns, r.ours_ns / r.theirs_ns, repeats);
  }
  const Row& by_ldlt = rows[rows.size() - 2];
  const Row& by_aba = rows[rows.size() - 1];
  if (!arm.is_closed_form())  // for the closed form "fd" is its one-pass solve, not LDLT
    std::printf(
        "peer pinocchio %s (%s) forward dynamics: fuzzyarm aba %.1f ns, fuzzyarm ldlt %.1f ns, aba/ldlt "
        "%.2fx\n",
        arm_name, path, by_aba.ours_ns, by_ldlt.ours_ns, by_aba.ours_ns / by_ldlt.ours_ns);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else {
      std::fprintf(stderr, "usage: %s [--smoke]\n", argv[0]);
      return 1;
    }
  }
  const long calls = smoke ? 20000 : 400000;
  const int repeats = smoke ? 3 : 11;
  bool ok = true;
  ok = compare(fuzzyarm::puma560<double>().value(), "puma560", calls, repeats) && ok;
  ok = compare(fuzzyarm::pelican<double>().value(), "pelican", calls, repeats) && ok;
  ok = compare(fuzzyarm::pelican_chain<double>().value(), "pelican", calls, repeats) && ok;
  ok = compare(fuzzyarm_generated::ur5::make<double>().value(), "ur5", calls, repeats) && ok;
  ok = compare(fuzzyarm_generated::panda::make<double>().value(), "panda", calls, repeats) && ok;
  return ok ? 0 : 2;
}
