// Arm model: closed form vs chain, energy, passivity, kinematics, validation, allocations.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fuzzyarm/model/models.hpp>
#include <random>

#include "alloc_counter.hpp"

using namespace fuzzyarm;
using fuzzyarm_test::AllocationGuard;

namespace {
template <int N>
Eigen::Matrix<double, N, 1> random_vector(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = u(rng);
  return v;
}
bool contains(const Error& e, const char* text) {
  return std::strstr(e.message(), text) != nullptr;
}

template <class Derived>
double rel(const Eigen::MatrixBase<Derived>& a, const Eigen::MatrixBase<Derived>& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-12);
}
}  // namespace

TEST_CASE("DH transform follows eqs. 5-10") {
  const DHParameters<double> p{0.3, 0.2, 0.5, 0.7, JointType::Revolute};
  const Eigen::Matrix4d t = dh_transform(p, 0.4);
  const double th = 0.7, al = 0.7;
  // Rz(theta) * Tz(d) * Tx(a) * Rx(alpha) by hand.
  CHECK(t(0, 0) == doctest::Approx(std::cos(th)));
  CHECK(t(0, 1) == doctest::Approx(-std::sin(th) * std::cos(al)));
  CHECK(t(2, 1) == doctest::Approx(std::sin(al)));
  CHECK(t(0, 3) == doctest::Approx(0.5 * std::cos(th)));
  CHECK(t(1, 3) == doctest::Approx(0.5 * std::sin(th)));
  CHECK(t(2, 3) == doctest::Approx(0.2));
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  const DHParameters<double> pr{0.1, 0.2, 0.0, 0.0, JointType::Prismatic};
  CHECK(dh_transform(pr, 0.5)(2, 3) == doctest::Approx(0.7));
}

TEST_CASE("Pelican closed form equals the DH/RNEA/CRBA chain at random states") {
  auto closed = pelican();
  auto chain = pelican_chain();
  REQUIRE(closed.ok());
  REQUIRE(chain.ok());
  CHECK(closed->is_closed_form());
  CHECK_FALSE(chain->is_closed_form());
  std::mt19937 rng(1);
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector2d q = random_vector<2>(rng, -M_PI, M_PI);
    const Eigen::Vector2d qd = random_vector<2>(rng, -5, 5);
    const Eigen::Vector2d qdd = random_vector<2>(rng, -20, 20);
    worst = std::max(worst, rel(chain->mass_matrix(q), closed->mass_matrix(q)));
    worst = std::max(worst, rel(chain->coriolis_centrifugal(q, qd), closed->coriolis_centrifugal(q, qd)));
    worst = std::max(worst, rel(chain->gravity(q), closed->gravity(q)));
    worst = std::max(worst, rel(chain->inverse_dynamics(q, qd, qdd), closed->inverse_dynamics(q, qd, qdd)));
    worst = std::max(worst, rel(chain->coriolis_matrix(q), closed->coriolis_matrix(q)));
    worst = std::max(worst, rel(chain->centrifugal_matrix(q), closed->centrifugal_matrix(q)));
  }
  CHECK(worst < 1e-10);
  // Hand values at q = 0: M11 = m1 lc1^2 + m2 (l1 + lc2)^2 + I1 + I2.
  const auto p = pelican_parameters();
  const double m11 = p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 + p.lc2) * (p.l1 + p.lc2) + p.I1 + p.I2;
  CHECK(closed->mass_matrix(Eigen::Vector2d::Zero())(0, 0) == doctest::Approx(m11).epsilon(1e-14));
  // Hanging down is an equilibrium; horizontal (q1 = pi/2) loads the shoulder with the full moment.
  CHECK(closed->gravity(Eigen::Vector2d::Zero()).norm() == doctest::Approx(0.0));
  CHECK(chain->gravity(Eigen::Vector2d(M_PI / 2, 0))[0] ==
        doctest::Approx((p.m1 * p.lc1 + p.m2 * (p.l1 + p.lc2)) * p.g).epsilon(1e-12));
}

TEST_CASE("eq. 2 split: B[qd qd] + C[qd^2] reproduces the Coriolis/centrifugal vector") {
  auto puma = puma560();
  REQUIRE(puma.ok());
  std::mt19937 rng(2);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix<double, 6, 1> q = random_vector<6>(rng, -M_PI, M_PI);
    const Eigen::Matrix<double, 6, 1> qd = random_vector<6>(rng, -3, 3);
    Eigen::Matrix<double, 15, 1> pairs;
    int c = 0;
    for (int j = 0; j < 6; ++j)
      for (int l = j + 1; l < 6; ++l) pairs[c++] = qd[j] * qd[l];
    const Eigen::Matrix<double, 6, 1> h =
        puma->coriolis_matrix(q) * pairs + puma->centrifugal_matrix(q) * qd.cwiseAbs2();
    CHECK(rel(h, puma->coriolis_centrifugal(q, qd)) < 1e-12);
    // A joint's own velocity never produces a centrifugal torque on itself: C_jj = 0.
    CHECK(puma->centrifugal_matrix(q).diagonal().cwiseAbs().maxCoeff() < 1e-12);
  }
}

// Christoffel matrix from central differences of M: C_kj = sum_i 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)
// qd_i
template <int N>
void check_passivity(const Arm<N>& arm, unsigned seed) {
  using V = Eigen::Matrix<double, N, 1>;
  using Mx = Eigen::Matrix<double, N, N>;
  std::mt19937 rng(seed);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const V q = random_vector<N>(rng, -M_PI, M_PI);
    const V qd = random_vector<N>(rng, -2, 2);
    std::array<Mx, N> dm;
    for (int i = 0; i < N; ++i) {
      const V e = V::Unit(i) * h;
      dm[i] = (arm.mass_matrix(q + e) - arm.mass_matrix(q - e)) / (2 * h);
    }
    Mx mdot = Mx::Zero(), c = Mx::Zero();
    for (int i = 0; i < N; ++i) mdot += dm[i] * qd[i];
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) c(k, j) += 0.5 * (dm[i](k, j) + dm[j](k, i) - dm[k](i, j)) * qd[i];
    const V n = arm.coriolis_centrifugal(q, qd);
    const double scale = std::max(1.0, n.norm());
    // Our Newton-Euler / closed-form vector equals the Christoffel C(q, qd) qd of our M.
    CHECK((c * qd - n).norm() < 1e-6 * scale);
    // Mdot - 2C is skew-symmetric, and qd^T (Mdot - 2C) qd = qd^T Mdot qd - 2 qd^T n = 0.
    const Mx s = mdot - 2 * c;
    CHECK((s + s.transpose()).norm() < 1e-6 * std::max(1.0, mdot.norm()));
    CHECK(std::abs(qd.dot(mdot * qd) - 2 * qd.dot(n)) < 1e-6 * std::max(1.0, std::abs(qd.dot(mdot * qd))));
  }
}

TEST_CASE("Mdot - 2C is skew-symmetric (Pelican closed form, Pelican chain, PUMA 560)") {
  check_passivity(*pelican(), 3);
  check_passivity(*pelican_chain(), 4);
  check_passivity(*puma560(), 5);
}

TEST_CASE("free motion conserves energy: RK4 at 1 ms over 10 s") {
  for (int which = 0; which < 2; ++which) {
    auto arm = which == 0 ? pelican() : pelican_chain();
    REQUIRE(arm.ok());
    const auto p = pelican_parameters();
    // Potential by hand: gravity along +x, so U = -g (m1 lc1 cos q1 + m2 (l1 cos q1 + lc2 cos(q1 + q2))).
    auto energy = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
      const double u = -p.g * (p.m1 * p.lc1 * std::cos(q[0]) +
                               p.m2 * (p.l1 * std::cos(q[0]) + p.lc2 * std::cos(q[0] + q[1])));
      return 0.5 * qd.dot(arm->mass_matrix(q) * qd) + u;
    };
    Eigen::Vector2d q(1.2, -0.7), qd(0.5, 2.0);
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    const double rest = energy(zero, zero);  // hanging at rest: the minimum
    const double e0 = energy(q, qd);
    CHECK(arm->potential_energy(q) ==
          doctest::Approx(e0 - 0.5 * qd.dot(arm->mass_matrix(q) * qd)).epsilon(1e-12));
    double worst = 0;
    for (int k = 0; k < 10000; ++k) {
      rk4_step(*arm, q, qd, zero, 1e-3);
      worst = std::max(worst, std::abs(energy(q, qd) - e0));
    }
    MESSAGE("relative energy drift over 10 s: " << worst / (e0 - rest));
    CHECK(worst / (e0 - rest) < 1e-6);
  }
}

TEST_CASE("RK4 converges at fourth order") {
  auto arm = pelican();
  const Eigen::Vector2d tau(1.0, 0.3);
  auto run = [&](int steps) {
    Eigen::Vector2d q(0.4, 0.2), qd(0, 0);
    for (int k = 0; k < steps; ++k) rk4_step(*arm, q, qd, tau, 1.0 / steps);
    return q;
  };
  const Eigen::Vector2d ref = run(4000);
  const double e1 = (run(100) - ref).norm(), e2 = (run(200) - ref).norm();
  CHECK(e1 / e2 > 12.0);  // 2^4 = 16 ideally
}

TEST_CASE("forward_dynamics inverts inverse_dynamics, with friction too") {
  std::array<JointFriction<double>, 2> fr{};
  fr[0] = {0.2, 0.5, 0.01};
  fr[1] = {0.1, 0.05, 0.02};
  auto pel = pelican()->with_friction(fr);
  REQUIRE(pel.ok());
  auto puma = puma560();
  std::mt19937 rng(6);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d q = random_vector<2>(rng, -3, 3), qd = random_vector<2>(rng, -3, 3),
                          qdd = random_vector<2>(rng, -10, 10);
    CHECK(rel(pel->forward_dynamics(q, qd, pel->inverse_dynamics(q, qd, qdd)), qdd) < 1e-10);
    // The closed form's one-pass solve (shared sin/cos, 2 x 2 LDLT) against Eigen's LDLT of its parts.
    const Eigen::Vector2d tau = random_vector<2>(rng, -100, 100);
    const Eigen::Vector2d by_parts = pel->mass_matrix(q).ldlt().solve(tau - pel->nonlinear_effects(q, qd));
    CHECK(rel(pel->forward_dynamics(q, qd, tau), by_parts) < 1e-13);
    const auto q6 = random_vector<6>(rng, -3, 3), qd6 = random_vector<6>(rng, -3, 3),
               qdd6 = random_vector<6>(rng, -10, 10);
    CHECK(rel(puma->forward_dynamics(q6, qd6, puma->inverse_dynamics(q6, qd6, qdd6)), qdd6) < 1e-9);
    // inverse dynamics = M qdd + N, eq. 1
    CHECK(rel(Eigen::Matrix<double, 6, 1>(puma->mass_matrix(q6) * qdd6 + puma->nonlinear_effects(q6, qd6)),
              puma->inverse_dynamics(q6, qd6, qdd6)) < 1e-12);
  }
  // Friction sign and magnitude: tanh smooth sign, viscous linear.
  CHECK(pel->friction(Eigen::Vector2d(1.0, -1.0))[0] == doctest::Approx(0.2 + 0.5 * std::tanh(100.0)));
  CHECK(pel->friction(Eigen::Vector2d(1.0, -1.0))[1] == doctest::Approx(-0.1 - 0.05 * std::tanh(50.0)));
  CHECK(pelican()->friction(Eigen::Vector2d(1.0, -1.0)).norm() == 0.0);
}

TEST_CASE("Pelican forward kinematics against hand-computed positions") {
  auto arm = pelican();
  const double l = 0.26;
  struct Case {
    double q1, q2, x, y;
  };
  const Case cases[] = {
      {0, 0, 2 * l, 0},             // hanging straight down (+x)
      {M_PI / 2, 0, 0, 2 * l},      // horizontal
      {M_PI / 2, -M_PI / 2, l, l},  // elbow bent back down
      {M_PI, 0, -2 * l, 0},         // straight up
      {0.3, 0.4, l * std::cos(0.3) + l * std::cos(0.7), l * std::sin(0.3) + l * std::sin(0.7)}};
  for (const Case& c : cases) {
    const Eigen::Matrix4d t = arm->end_effector_pose(Eigen::Vector2d(c.q1, c.q2));
    CHECK(t(0, 3) == doctest::Approx(c.x).epsilon(1e-12));
    CHECK(t(1, 3) == doctest::Approx(c.y).epsilon(1e-12));
    CHECK(std::abs(t(2, 3)) < 1e-15);
    CHECK(t(0, 0) == doctest::Approx(std::cos(c.q1 + c.q2)));
    std::array<Eigen::Matrix4d, 2> poses;
    arm->link_poses(Eigen::Vector2d(c.q1, c.q2), poses);
    CHECK(poses[0](0, 3) == doctest::Approx(l * std::cos(c.q1)));
    CHECK(poses[0](1, 3) == doctest::Approx(l * std::sin(c.q1)));
    CHECK((poses[1] - t).norm() == 0.0);
  }
}

template <int N>
void check_jacobian(const Arm<N>& arm, unsigned seed) {
  using V = Eigen::Matrix<double, N, 1>;
  std::mt19937 rng(seed);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const V q = random_vector<N>(rng, -M_PI, M_PI);
    const Eigen::Matrix<double, 6, N> j = arm.jacobian(q);
    const Eigen::Matrix4d t0 = arm.end_effector_pose(q);
    for (int i = 0; i < N; ++i) {
      const Eigen::Matrix4d tp = arm.end_effector_pose(q + V::Unit(i) * h);
      const Eigen::Matrix4d tm = arm.end_effector_pose(q - V::Unit(i) * h);
      const Eigen::Vector3d v = (tp.topRightCorner<3, 1>() - tm.topRightCorner<3, 1>()) / (2 * h);
      // Angular velocity from Rdot R^T = [w]x.
      const Eigen::Matrix3d rdot = (tp.topLeftCorner<3, 3>() - tm.topLeftCorner<3, 3>()) / (2 * h);
      const Eigen::Matrix3d w = rdot * t0.topLeftCorner<3, 3>().transpose();
      const Eigen::Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
      CHECK((j.template block<3, 1>(0, i) - v).norm() < 1e-8);
      CHECK((j.template block<3, 1>(3, i) - omega).norm() < 1e-8);
    }
  }
}

TEST_CASE("Jacobian matches finite differences of forward kinematics") {
  check_jacobian(*pelican(), 7);
  check_jacobian(*puma560(), 8);
  // A chain with a prismatic joint.
  std::array<DHParameters<double>, 2> dh{};
  dh[0] = {0.0, 0.1, 0.2, M_PI / 2, JointType::Revolute};
  dh[1] = {0.3, 0.4, 0.1, 0.5, JointType::Prismatic};
  std::array<LinkInertia<double>, 2> links{};
  for (auto& l : links) {
    l.mass = 1.0;
    l.com = Eigen::Vector3d(0.01, -0.02, 0.05);
    l.inertia = Eigen::Vector3d(0.01, 0.02, 0.025).asDiagonal();
  }
  auto rp = Arm<2>::serial_chain(dh, links, Eigen::Vector3d(0, 0, -9.81), Eigen::Vector2d(10, 10));
  REQUIRE(rp.ok());
  check_jacobian(*rp, 9);
  check_passivity(*rp, 10);
}

TEST_CASE("variations keep the closed form closed and agree with the chain") {
  auto closed = pelican();
  auto chain = pelican_chain();
  std::mt19937 rng(11);
  auto p1 = closed->with_tip_payload(0.7), p2 = chain->with_tip_payload(0.7);
  auto s1 = closed->with_scaled_inertia(1.3), s2 = chain->with_scaled_inertia(1.3);
  REQUIRE(p1.ok());
  REQUIRE(p2.ok());
  REQUIRE(s1.ok());
  REQUIRE(s2.ok());
  CHECK(p1->is_closed_form());
  CHECK(s1->is_closed_form());
  CHECK_FALSE(p2->is_closed_form());
  const auto pp = p1->two_link_parameters();
  CHECK(pp.m2 == doctest::Approx(2.0458 + 0.7));
  CHECK(pp.lc2 == doctest::Approx((2.0458 * 0.0229 + 0.7 * 0.26) / (2.0458 + 0.7)));
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d q = random_vector<2>(rng, -3, 3), qd = random_vector<2>(rng, -3, 3),
                          qdd = random_vector<2>(rng, -9, 9);
    CHECK(rel(p1->inverse_dynamics(q, qd, qdd), p2->inverse_dynamics(q, qd, qdd)) < 1e-10);
    CHECK(rel(s1->inverse_dynamics(q, qd, qdd), s2->inverse_dynamics(q, qd, qdd)) < 1e-10);
    CHECK(rel(s1->inverse_dynamics(q, qd, qdd), Eigen::Vector2d(1.3 * closed->inverse_dynamics(q, qd, qdd))) <
          1e-12);
    // A payload at the tip weighs m g at the tip: extra gravity torque = J_v^T (-m g).
    const Eigen::Vector2d extra = p1->gravity(q) - closed->gravity(q);
    const Eigen::Matrix<double, 6, 2> j = closed->jacobian(q);
    const Eigen::Vector2d expect = j.topRows<3>().transpose() * (-0.7 * closed->gravity_vector());
    CHECK(rel(extra, expect) < 1e-10);
  }
  CHECK(p1->mass_matrix(Eigen::Vector2d(0.1, 0.2))(1, 1) >
        closed->mass_matrix(Eigen::Vector2d(0.1, 0.2))(1, 1));
  auto puma_heavy = puma560()->with_tip_payload(2.0);
  REQUIRE(puma_heavy.ok());
  CHECK(puma_heavy->link(5).mass == doctest::Approx(2.09));
}

TEST_CASE("validation names the bad field and value") {
  auto base = pelican_parameters();
  auto bad = base;
  bad.m1 = -1.0;
  auto r = Arm<2>::two_link(bad);
  REQUIRE_FALSE(r.ok());
  CHECK(contains(r.error(), "m1 is -1"));
  bad = base;
  bad.I2 = std::nan("");
  CHECK(contains(Arm<2>::two_link(bad).error(), "I2 is nan"));
  bad = base;
  bad.torque_limits[1] = 0.0;
  CHECK(contains(Arm<2>::two_link(bad).error(), "torque limit of joint 2 is 0"));
  bad = base;
  bad.friction[0].coulomb = -0.5;
  CHECK(contains(Arm<2>::two_link(bad).error(), "coulomb is -0.5"));
  bad = base;
  bad.l2 = 0.0;
  CHECK(contains(Arm<2>::two_link(bad).error(), "l2 is 0"));
  bad = base;
  bad.m1 = 1e200;  // finite, but M and N would overflow
  CHECK(contains(Arm<2>::two_link(bad).error(), "m1 is 1e200; its magnitude must be at most 1e100"));
  bad = base;
  bad.friction[1].viscous = 1e120;
  CHECK(contains(Arm<2>::two_link(bad).error(), "a friction parameter of joint 2 is 1e120"));

  const auto chain = pelican_chain();
  auto links = chain->links();
  auto dh = chain->dh();
  const Eigen::Vector3d g = chain->gravity_vector();
  const Eigen::Vector2d lim = chain->torque_limits();
  links[1].mass = -2.5;
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "link 2 mass is -2.5"));
  links[1].mass = 1e300;
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "the mass of link 2 is 1e300"));
  CHECK(contains(Arm<2, float>::serial_chain(
                     chain->cast<float>().dh(),
                     [&] {
                       auto lf = chain->cast<float>().links();
                       lf[0].mass = 1e20f;
                       return lf;
                     }(),
                     g.cast<float>(), lim.cast<float>())
                     .error(),
                 "the mass of link 1 is 1"));
  links = chain->links();
  links[0].inertia(0, 1) = 0.01;
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "link 1 inertia is not symmetric"));
  links = chain->links();
  links[0].inertia(2, 2) = -0.1;
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(),
                 "link 1 inertia is not positive semidefinite"));
  links = chain->links();
  links[1].com[2] = std::nan("");
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "link 2 com[2] is nan"));
  links = chain->links();
  dh[0].alpha = std::nan("");
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "dh row 1 alpha is nan"));
  dh = chain->dh();
  CHECK(contains(Arm<2>::serial_chain(dh, links, Eigen::Vector3d(0, std::nan(""), 0), lim).error(),
                 "gravity[1] is nan"));
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, Eigen::Vector2d(-1, 5)).error(),
                 "torque limit of joint 1 is -1"));
  std::array<JointFriction<double>, 2> fr{};
  fr[1].viscous = -0.1;
  CHECK(contains(chain->with_friction(fr).error(), "joint 2: viscous is -0.1"));
  fr[1] = {0.0, 0.0, 0.0};
  CHECK(contains(chain->with_friction(fr).error(), "velocity_scale is 0"));
  links[1].mass = 0.0;
  links[1].inertia.setZero();
  CHECK(contains(Arm<2>::serial_chain(dh, links, g, lim).error(), "not positive definite"));
  CHECK(contains(chain->with_tip_payload(-1.0).error(), "payload mass is -1"));
  CHECK(contains(chain->with_scaled_inertia(0.0).error(), "mass_scale is 0"));
}

template <int N>
void check_no_allocation(const Arm<N>& arm) {
  using V = Eigen::Matrix<double, N, 1>;
  V q = V::Constant(0.3), qd = V::Constant(-0.2), tau = V::Constant(0.1);
  std::array<Eigen::Matrix4d, N> poses;
  double sink = 0;
  AllocationGuard g;
  sink += arm.mass_matrix(q).sum();
  sink += arm.nonlinear_effects(q, qd).sum();
  sink += arm.coriolis_centrifugal(q, qd).sum();
  sink += arm.gravity(q).sum();
  sink += arm.inverse_dynamics(q, qd, tau).sum();
  sink += arm.forward_dynamics(q, qd, tau).sum();
  sink += arm.end_effector_pose(q).sum();
  arm.link_poses(q, poses);
  sink += arm.jacobian(q).sum();
  rk4_step(arm, q, qd, tau, 1e-3);
  CHECK(g.allocations() == 0);
  CHECK(std::isfinite(sink + q.sum()));
}

TEST_CASE("per-step methods allocate nothing (Arm<2>, Arm<6>)") {
  check_no_allocation(*pelican());
  check_no_allocation(*pelican_chain());
  check_no_allocation(*puma560());
}

TEST_CASE("float instantiation agrees with double within float tolerance") {
  auto pf = pelican<float>();
  auto pd = pelican();
  REQUIRE(pf.ok());
  const Arm<2, float> cast = pd->cast<float>();
  CHECK(cast.is_closed_form());
  auto puma_f = puma560()->cast<float>();
  auto puma_f2 = puma560<float>();
  REQUIRE(puma_f2.ok());
  std::mt19937 rng(12);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q = random_vector<2>(rng, -3, 3), qd = random_vector<2>(rng, -3, 3),
                          tau = random_vector<2>(rng, -5, 5);
    const Eigen::Vector2f qf = q.cast<float>(), qdf = qd.cast<float>(), tauf = tau.cast<float>();
    CHECK(rel(Eigen::Vector2d(pf->forward_dynamics(qf, qdf, tauf).cast<double>()),
              pd->forward_dynamics(q, qd, tau)) < 1e-4);
    CHECK(rel(Eigen::Vector2d(cast.nonlinear_effects(qf, qdf).cast<double>()), pd->nonlinear_effects(q, qd)) <
          1e-4);
    const auto q6 = random_vector<6>(rng, -3, 3), qd6 = random_vector<6>(rng, -3, 3);
    const Eigen::Matrix<float, 6, 1> q6f = q6.cast<float>(), qd6f = qd6.cast<float>();
    const Eigen::Matrix<double, 6, 1> nd = puma560()->nonlinear_effects(q6, qd6);
    CHECK(rel(Eigen::Matrix<double, 6, 1>(puma_f.nonlinear_effects(q6f, qd6f).cast<double>()), nd) < 1e-4);
    CHECK(rel(Eigen::Matrix<double, 6, 1>(puma_f2->nonlinear_effects(q6f, qd6f).cast<double>()), nd) < 1e-4);
  }
  Eigen::Vector2f q(0.1f, 0.2f), qd(0, 0);
  rk4_step(*pf, q, qd, Eigen::Vector2f(0, 0), 1e-3f);
  CHECK(std::isfinite(q.sum()));
}
