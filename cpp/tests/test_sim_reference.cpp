#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fuzzyarm/sim/reference.hpp>

#include "alloc_counter.hpp"

using fuzzyarm::sim::QuinticReference;
using fuzzyarm::sim::SinusoidReference;
using fuzzyarm::sim::StepReference;

TEST_CASE("step reference: home before t0, target after, zero derivatives") {
  auto r = StepReference<3>::make(Eigen::Vector3d(0, 0.1, -0.2), Eigen::Vector3d(1.0, -0.5, 0.3), 0.0);
  REQUIRE(r.ok());
  const auto before = r->at(-1e-9);
  const auto at0 = r->at(0.0);
  CHECK(before.q == Eigen::Vector3d(0, 0.1, -0.2));
  CHECK(at0.q == Eigen::Vector3d(1.0, -0.5, 0.3));
  CHECK(r->at(10.0).q == Eigen::Vector3d(1.0, -0.5, 0.3));
  CHECK(at0.qd.isZero(0));
  CHECK(at0.qdd.isZero(0));
}

TEST_CASE("quintic reference: boundary conditions, hold, derivatives by finite differences") {
  const Eigen::Vector2d q0(0.2, -1.0), qf(1.4, 0.5);
  const double T = 2.0, t0 = 0.5;
  auto made = QuinticReference<2>::make(q0, qf, T, t0);
  REQUIRE(made.ok());
  const auto& r = *made;
  for (double t : {0.0, t0}) {
    const auto s = r.at(t);
    CHECK((s.q - q0).norm() < 1e-15);
    CHECK(s.qd.norm() < 1e-15);
    CHECK(s.qdd.norm() < 1e-15);
  }
  for (double t : {t0 + T, t0 + T + 3.0}) {
    const auto s = r.at(t);
    CHECK((s.q - qf).norm() < 1e-15);
    CHECK(s.qd.norm() < 1e-13);
    CHECK(s.qdd.norm() < 1e-13);
  }
  // Midpoint: s(1/2) = 1/2, s'(1/2) = 15/8, s''(1/2) = 0.
  const auto mid = r.at(t0 + T / 2);
  CHECK((mid.q - (q0 + qf) / 2).norm() < 1e-14);
  CHECK((mid.qd - (qf - q0) * (15.0 / 8.0) / T).norm() < 1e-13);
  CHECK(mid.qdd.norm() < 1e-12);
  // Central differences: error O(h^2), so 1e-6 at h = 1e-4 would fail for a wrong derivative.
  const double h = 1e-4;
  for (double t = t0 + 0.05; t < t0 + T - 0.05; t += 0.1) {
    const auto a = r.at(t - h), b = r.at(t + h), c = r.at(t);
    CHECK(((b.q - a.q) / (2 * h) - c.qd).norm() < 1e-6);
    CHECK(((b.qd - a.qd) / (2 * h) - c.qdd).norm() < 1e-5);
  }
  // Monotone from q0 to qf.
  double prev = q0[0];
  for (double t = t0; t <= t0 + T; t += 0.01) {
    CHECK(r.at(t).q[0] >= prev - 1e-15);
    prev = r.at(t).q[0];
  }
}

TEST_CASE("sinusoid reference: values and exact derivatives") {
  const double pi = 3.14159265358979323846;
  const Eigen::Vector2d c(0.5, -0.1), a(0.3, 1.0), f(0.5, 2.0), phi(0.0, pi / 2);
  auto made = SinusoidReference<2>::make(c, a, f, phi);
  REQUIRE(made.ok());
  const auto& r = *made;
  // Joint 0 at t = 0.5 s: sin(pi/2) = 1; joint 1 at t = 0: sin(pi/2) = 1.
  CHECK(r.at(0.5).q[0] == doctest::Approx(0.8).epsilon(1e-14));
  CHECK(r.at(0.5).qd[0] == doctest::Approx(0.0).epsilon(1e-14));
  CHECK(r.at(0.5).qdd[0] == doctest::Approx(-0.3 * pi * pi).epsilon(1e-14));
  CHECK(r.at(0.0).q[1] == doctest::Approx(0.9).epsilon(1e-14));
  CHECK(r.at(0.0).qd[0] == doctest::Approx(0.3 * pi).epsilon(1e-14));
  const double h = 1e-5;
  for (double t = 0.0; t < 3.0; t += 0.137) {
    const auto m = r.at(t - h), p = r.at(t + h), s = r.at(t);
    CHECK(((p.q - m.q) / (2 * h) - s.qd).norm() < 1e-6);
    CHECK(((p.qd - m.qd) / (2 * h) - s.qdd).norm() < 1e-4);
    // qdd = -w^2 (q - c)
    const Eigen::Vector2d w = 2 * pi * f;
    CHECK((s.qdd + w.cwiseProduct(w).cwiseProduct(s.q - c)).norm() < 1e-12);
  }
}

TEST_CASE("reference validation names the bad value") {
  auto bad_T = QuinticReference<2>::make(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), 0.0);
  REQUIRE_FALSE(bad_T.ok());
  CHECK(std::strcmp(bad_T.error().message(), "quintic duration T is 0; it must be finite and > 0") == 0);
  auto bad_q = StepReference<2>::make(Eigen::Vector2d(0, std::nan("")), Eigen::Vector2d::Ones());
  REQUIRE_FALSE(bad_q.ok());
  CHECK(std::strcmp(bad_q.error().message(), "step start q0 of joint 1 is nan; it must be finite") == 0);
  auto bad_f =
      SinusoidReference<2>::make(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), Eigen::Vector2d(1, -2));
  REQUIRE_FALSE(bad_f.ok());
  CHECK(std::strcmp(bad_f.error().message(),
                    "sinusoid frequency of joint 1 is -2 Hz; it must be finite and >= 0") == 0);
}

TEST_CASE("reference evaluation is allocation-free, float works") {
  auto q = QuinticReference<6, float>::make(Eigen::Matrix<float, 6, 1>::Zero(),
                                            Eigen::Matrix<float, 6, 1>::Ones(), 1.0f);
  auto s = SinusoidReference<6, float>::make(Eigen::Matrix<float, 6, 1>::Zero(),
                                             Eigen::Matrix<float, 6, 1>::Ones(),
                                             Eigen::Matrix<float, 6, 1>::Ones());
  auto st =
      StepReference<6, float>::make(Eigen::Matrix<float, 6, 1>::Zero(), Eigen::Matrix<float, 6, 1>::Ones());
  REQUIRE(q.ok());
  REQUIRE(s.ok());
  REQUIRE(st.ok());
  float acc = 0;
  fuzzyarm_test::AllocationGuard g;
  for (int k = 0; k < 1000; ++k) {
    const float t = float(k) * 1e-3f;
    acc += q->at(t).q.sum() + s->at(t).qdd.sum() + st->at(t).q.sum();
  }
  CHECK(g.allocations() == 0);
  CHECK(std::isfinite(acc));
  CHECK(q->at(1.0f).q[0] == doctest::Approx(1.0f));
}
