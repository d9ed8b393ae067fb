// Closed-loop simulation: a controller at Ts with zero-order-held torque, the plant
// integrated by RK4 with `substeps` steps per control period, the paper's band-limited
// white-noise disturbance and measurement noise. Python never steps this loop.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <new>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "../control/types.hpp"
#include "../core/result.hpp"
#include "../model/arm.hpp"
#include "../model/integrator.hpp"
#include "metrics.hpp"
#include "noise.hpp"
#include "reference.hpp"

namespace fuzzyarm {
namespace sim {

// Where the disturbance enters (the paper's "40 % of the input signal", sigma_i = 0.40 U_i).
enum class DisturbanceInjection {
  None,
  Torque,     // added to the plant's input torque; U_i = |G_i(q_d)|, Tn = 1 ms
  Reference,  // added to the position reference the controller sees; U_i = step amplitude
};

inline const char* to_string(DisturbanceInjection d) noexcept {
  switch (d) {
    case DisturbanceInjection::None:
      return "none";
    case DisturbanceInjection::Torque:
      return "torque";
    case DisturbanceInjection::Reference:
      return "reference";
  }
  return "?";
}

template <int N>
struct SimulationOptions {
  using Vector = JointVector<double, N>;
  double duration = 3.0;  // [s]
  double Ts = 1e-3;       // control period [s]
  int substeps = 10;      // RK4 steps per control period
  DisturbanceInjection injection = DisturbanceInjection::None;
  Vector disturbance_sigma = every_joint<Vector>(0.0);     // [N m] or [rad], per joint
  double disturbance_Tn = 1e-3;                            // noise sample time [s]
  Vector measurement_sigma_q = every_joint<Vector>(0.0);   // [rad], held for one control period
  Vector measurement_sigma_qd = every_joint<Vector>(0.0);  // [rad/s]
  std::uint64_t seed = 0;
  // A state beyond this (|q| or |qd|) or a non-finite state ends the run early: diverged.
  double divergence_limit = 1e3;
  bool record = true;  // false: summary only (for tuning); nothing per sample is stored
  // Set by another thread to stop the run early (Ctrl-C from Python); polled every
  // kCancelPollSamples samples, so the per-sample loop stays branch-light.
  const std::atomic<bool>* cancel = nullptr;

  // A run-time joint count: each per-joint vector as n entries (one value stands for every joint).
  Status fit_joint_count(int n) noexcept {
    return first_error(fuzzyarm::fit_joint_count(disturbance_sigma, n, "disturbance_sigma"),
                       fuzzyarm::fit_joint_count(measurement_sigma_q, n, "measurement_sigma_q"),
                       fuzzyarm::fit_joint_count(measurement_sigma_qd, n, "measurement_sigma_qd"));
  }
};

// Bounds that keep a run finite in time and memory; each error says which bound and why.
inline constexpr int kMaxSubsteps = 10000;        // RK4 steps per control period
inline constexpr double kMaxSamples = 1e9;        // control samples of one run (record=false)
inline constexpr long kCancelPollSamples = 4096;  // samples between two reads of `cancel`

// Control samples a validated run takes: round(duration / Ts).
template <int N>
long sample_count(const SimulationOptions<N>& o) noexcept {
  return static_cast<long>(std::llround(o.duration / o.Ts));
}

// Bytes a recorded run allocates for its per-sample tables (0 with record = false).
// For a run-time count, of `joints` joints (by default the capacity: an upper bound).
template <int N>
double recorded_bytes(const SimulationOptions<N>& o, int joints = joint_capacity<N>) noexcept {
  if (!o.record) return 0.0;
  const double per_sample =
      sizeof(double) * (1 + 9.0 * joints) + sizeof(std::uint32_t) + sizeof(std::uint8_t) + sizeof(int);
  return per_sample * (o.duration / o.Ts);
}

template <int N>
Status validate(const SimulationOptions<N>& o) noexcept {
  if (!(o.duration > 0) || !std::isfinite(o.duration))
    return Error::make(ErrorKind::invalid_value, "duration must be positive and finite, got ", o.duration);
  if (!(o.Ts > 0) || !std::isfinite(o.Ts))
    return Error::make(ErrorKind::invalid_value, "Ts must be positive and finite, got ", o.Ts);
  if (o.substeps < 1 || o.substeps > kMaxSubsteps)
    return Error::make(ErrorKind::limit_exceeded, "substeps must be in [1, ", kMaxSubsteps,
                       "] (more gives no accuracy at any sane Ts), got ", o.substeps);
  if (o.duration / o.Ts > kMaxSamples)
    return Error::make(ErrorKind::limit_exceeded, "duration / Ts = ", o.duration / o.Ts,
                       " samples is more than the limit of ", kMaxSamples);
  if (sample_count(o) < 1)
    return Error::make(ErrorKind::invalid_value, "duration ", o.duration,
                       " s is shorter than one control sample (Ts = ", o.Ts, " s)");
  if (!(o.disturbance_Tn > 0) || !std::isfinite(o.disturbance_Tn))
    return Error::make(ErrorKind::invalid_value, "disturbance_Tn must be positive and finite, got ",
                       o.disturbance_Tn);
  if (o.measurement_sigma_q.size() != o.disturbance_sigma.size() ||
      o.measurement_sigma_qd.size() != o.disturbance_sigma.size())
    return Error::make(
        ErrorKind::size_mismatch, "disturbance_sigma, measurement_sigma_q and measurement_sigma_qd have ",
        static_cast<long>(o.disturbance_sigma.size()), ", ", static_cast<long>(o.measurement_sigma_q.size()),
        " and ", static_cast<long>(o.measurement_sigma_qd.size()), " entries; they must match");
  for (int i = 0; i < o.disturbance_sigma.size(); ++i) {
    if (!(o.disturbance_sigma[i] >= 0) || !std::isfinite(o.disturbance_sigma[i]))
      return Error::make(ErrorKind::invalid_value, "disturbance_sigma[", i, "] must be finite and >= 0, got ",
                         o.disturbance_sigma[i]);
    if (!(o.measurement_sigma_q[i] >= 0) || !std::isfinite(o.measurement_sigma_q[i]))
      return Error::make(ErrorKind::invalid_value, "measurement_sigma_q[", i,
                         "] must be finite and >= 0, got ", o.measurement_sigma_q[i]);
    if (!(o.measurement_sigma_qd[i] >= 0) || !std::isfinite(o.measurement_sigma_qd[i]))
      return Error::make(ErrorKind::invalid_value, "measurement_sigma_qd[", i,
                         "] must be finite and >= 0, got ", o.measurement_sigma_qd[i]);
  }
  if (!(o.divergence_limit > 0))
    return Error::make(ErrorKind::invalid_value, "divergence_limit must be positive, got ",
                       o.divergence_limit);
  return Status::success();
}

// Any of the three references, dispatched once per simulation (not per sample).
template <int N>
using AnyReference = std::variant<StepReference<N>, QuinticReference<N>, SinusoidReference<N>>;

template <int N>
struct SimulationResult {
  using Table = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor>;
  using Vector = JointVector<double, N>;
  // Per control sample k (time t_k = k Ts), when options.record: the true state at t_k,
  // the nominal reference, the controller's torque (held over [t_k, t_k+1)), the
  // disturbance then, and the controller's status.
  Eigen::VectorXd t;
  Table q, qd, q_ref, qd_ref, qdd_ref, torque, disturbance;
  // What the fuzzy term did (eq. 29): the controller's tau_fuzzy (zero for controllers
  // without one) and the plant's true Coriolis/centrifugal torque B + C at the true state.
  Table fuzzy_torque, coriolis_centrifugal;
  Eigen::Matrix<std::uint32_t, Eigen::Dynamic, 1> saturated_mask;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> fault;
  Eigen::VectorXi fuzzy_no_rule;
  // Always: a summary for costs, from streaming accumulators over the samples run.
  IntegralAccumulator<N, double> integrals;
  int samples = 0;            // control samples run
  int saturated_samples = 0;  // samples with any joint saturated
  int fault_samples = 0;
  bool diverged = false;
  bool cancelled = false;  // stopped by options.cancel before the end
  Vector final_q = zero_vector<Vector>(), final_qd = zero_vector<Vector>();
  Vector final_error = zero_vector<Vector>();
};

// U_i of the paper's "40 %" for a step to q_d (see DisturbanceInjection).
template <int N, class Plant>
JointVector<double, N> disturbance_scale(const Plant& plant, const JointVector<double, N>& q_home,
                                         const JointVector<double, N>& q_target,
                                         DisturbanceInjection injection) noexcept {
  if (injection == DisturbanceInjection::Torque)
    return plant.gravity(q_target.template cast<typename Plant::Scalar>()).template cast<double>().cwiseAbs();
  if (injection == DisturbanceInjection::Reference) return (q_target - q_home).cwiseAbs();
  return JointVector<double, N>::Zero(q_target.size());
}

// A plant's joint count: its N, or for a run-time count the one it was built with.
template <class Plant>
int plant_joint_count(const Plant& plant) noexcept {
  if constexpr (Plant::dof == kAnyJoints)
    return plant.joint_count();
  else
    return (void)plant, Plant::dof;
}

namespace detail {

template <class Controller, class = void>
struct HasFuzzyTorque : std::false_type {};
template <class Controller>
struct HasFuzzyTorque<Controller, std::void_t<decltype(std::declval<const Controller&>().fuzzy_torque())>>
    : std::true_type {};

// Every per-sample table to `rows` rows; `keep`: keep the first rows (shrinking after an early end).
template <int N>
void resize_record(SimulationResult<N>& out, long rows, int joints, bool keep) {
  auto fit = [&](auto& table, auto... cols) {
    if (keep)
      table.conservativeResize(rows, cols...);
    else
      table.resize(rows, cols...);
  };
  fit(out.t);
  for (auto* table : {&out.q, &out.qd, &out.q_ref, &out.qd_ref, &out.qdd_ref, &out.torque, &out.disturbance,
                      &out.fuzzy_torque, &out.coriolis_centrifugal})
    fit(*table, joints);
  fit(out.saturated_mask);
  fit(out.fault);
  fit(out.fuzzy_no_rule);
}

template <int N, class Plant, class Controller, class Reference>
void run_loop(const Plant& plant, Controller& controller, const Reference& reference,
              const SimulationOptions<N>& o, const JointVector<double, N>& q0,
              const JointVector<double, N>& qd0, SimulationResult<N>& out) noexcept {
  static_assert(Plant::dof == N, "the plant's joint count is the simulation's");
  using S = typename Plant::Scalar;
  using Vector = JointVector<double, N>;
  using SVector = JointVector<S, N>;
  const int n = static_cast<int>(q0.size());  // checked against the plant by simulate()
  const long steps = sample_count(o);
  // Independent streams: 0 disturbance, 1 position noise, 2 velocity noise.
  auto disturbance =
      BandLimitedWhiteNoise<N, double>::from_sigma(o.disturbance_Tn, o.disturbance_sigma, o.seed, 0);
  auto noise_q = BandLimitedWhiteNoise<N, double>::from_sigma(o.Ts, o.measurement_sigma_q, o.seed, 1);
  auto noise_qd = BandLimitedWhiteNoise<N, double>::from_sigma(o.Ts, o.measurement_sigma_qd, o.seed, 2);
  const bool measure_noise = o.measurement_sigma_q.any() || o.measurement_sigma_qd.any();

  SVector q = q0.template cast<S>(), qd = qd0.template cast<S>();
  ArmState<N, S> measured;
  measured.q = q;
  measured.qd = qd;
  controller.reset(measured);
  const S h = static_cast<S>(o.Ts / o.substeps);
  out.integrals.reset();
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * o.Ts;
    const auto nominal = reference.at(t);
    JointReference<N, S> seen;
    seen.q = nominal.q.template cast<S>();
    seen.qd = nominal.qd.template cast<S>();
    seen.qdd = nominal.qdd.template cast<S>();
    Vector d = Vector::Zero(n);
    if (o.injection != DisturbanceInjection::None) d = disturbance->value(t);
    if (o.injection == DisturbanceInjection::Reference) seen.q += d.template cast<S>();
    measured.q = q;
    measured.qd = qd;
    if (measure_noise) {
      measured.q += noise_q->sample(k).template cast<S>();
      measured.qd += noise_qd->sample(k).template cast<S>();
    }
    const SVector tau = controller.update(measured, seen);
    const ControlStatus& status = controller.status();
    const Vector error = nominal.q - q.template cast<double>();
    out.integrals.update(t, error, tau.template cast<double>());
    out.saturated_samples += status.saturated_mask != 0;
    out.fault_samples += status.fault;
    if (o.record) {
      out.t[k] = t;
      out.q.row(k) = q.template cast<double>().transpose();
      out.qd.row(k) = qd.template cast<double>().transpose();
      out.q_ref.row(k) = nominal.q.transpose();
      out.qd_ref.row(k) = nominal.qd.transpose();
      out.qdd_ref.row(k) = nominal.qdd.transpose();
      out.torque.row(k) = tau.template cast<double>().transpose();
      out.disturbance.row(k) = d.transpose();
      if constexpr (HasFuzzyTorque<Controller>::value)
        out.fuzzy_torque.row(k) = controller.fuzzy_torque().template cast<double>().transpose();
      else
        out.fuzzy_torque.row(k).setZero();
      out.coriolis_centrifugal.row(k) = plant.coriolis_centrifugal(q, qd).template cast<double>().transpose();
      out.saturated_mask[k] = status.saturated_mask;
      out.fault[k] = status.fault;
      out.fuzzy_no_rule[k] = status.fuzzy_no_rule;
    }
    out.samples = static_cast<int>(k + 1);
    // Zero-order hold over the control period; a torque disturbance with Tn < Ts changes
    // inside it, so it is read at every substep.
    for (int j = 0; j < o.substeps; ++j) {
      SVector applied = tau;
      if (o.injection == DisturbanceInjection::Torque)
        applied += disturbance->value(t + j * static_cast<double>(h)).template cast<S>();
      rk4_step(plant, q, qd, applied, h);
    }
    bool bad = false;
    for (int i = 0; i < n; ++i)
      bad |= !(std::abs(static_cast<double>(q[i])) <= o.divergence_limit) ||
             !(std::abs(static_cast<double>(qd[i])) <= o.divergence_limit);
    if (bad) {
      out.diverged = true;
      break;
    }
    if (o.cancel && (k + 1) % kCancelPollSamples == 0 && o.cancel->load(std::memory_order_relaxed)) {
      out.cancelled = true;
      break;
    }
  }
  if (o.record && out.samples < steps) resize_record(out, out.samples, n, true);  // keep only what ran
  out.final_q = q.template cast<double>();
  out.final_qd = qd.template cast<double>();
  out.final_error = reference.at(out.samples * o.Ts).q - out.final_q;
}

}  // namespace detail

// Sizes the per-sample tables before the noexcept loop, so a failed allocation surfaces to
// the caller (std::bad_alloc where exceptions exist) instead of terminating inside it.
template <int N>
void allocate_record(const SimulationOptions<N>& o, int joints, SimulationResult<N>& out) {
  if (o.record) detail::resize_record(out, sample_count(o), joints, false);
}

// One closed-loop run from (q0, qd0). The controller is copied, so the caller's stays as is.
// Plant: Arm<N, S>, or any model with its calls (Scalar, dof, Vector, forward_dynamics, and
// coriolis_centrifugal for the record), such as TwoLinkClosedForm<S>.
// The controller's sample time must be the simulation's control period: a controller
// designed for another Ts (its filters, integrators, tuning law) would run silently wrong.
template <int N, class Plant, class Controller>
Result<SimulationResult<N>> simulate(
    const Plant& plant, const Controller& controller, const AnyReference<N>& reference,
    const SimulationOptions<N>& given_options,
    const JointVector<double, N>& given_q0 = zero_vector<JointVector<double, N>>(),
    const JointVector<double, N>& given_qd0 = zero_vector<JointVector<double, N>>()) {
  // A run-time count: the plant's; the options' per-joint vectors fitted to it, an empty initial
  // state taken as zero, and every other size checked.
  using Vector = JointVector<double, N>;
  const int n = plant_joint_count(plant);
  SimulationOptions<N> options = given_options;
  Vector q0 = given_q0, qd0 = given_qd0;
  if constexpr (N == kAnyJoints) {
    if (Status s = check_joint_count<N>(n); !s) return s.error();
    if (Status s = options.fit_joint_count(n); !s) return s.error();
    if (q0.size() == 0) q0 = Vector::Zero(n);
    if (qd0.size() == 0) qd0 = Vector::Zero(n);
    if (q0.size() != n || qd0.size() != n)
      return Error::make(ErrorKind::size_mismatch, "the initial state has ", static_cast<long>(q0.size()),
                         " and ", static_cast<long>(qd0.size()), " entries; the plant has ", n, " joints");
    if (controller.joint_count() != n)
      return Error::make(ErrorKind::size_mismatch, "the controller has ", controller.joint_count(),
                         " joints; the plant has ", n);
    const long ref_joints =
        std::visit([](const auto& r) { return static_cast<long>(r.at(0.0).q.size()); }, reference);
    if (ref_joints != n)
      return Error::make(ErrorKind::size_mismatch, "the reference has ", ref_joints,
                         " joints; the plant has ", n);
  }
  if (Status s = validate(options); !s) return s.error();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(q0[i]) || !std::isfinite(qd0[i]))
      return Error::make(ErrorKind::invalid_value, "initial state of joint ", i, " is not finite");
  if (std::abs(controller.sample_time() - options.Ts) > 1e-9 * options.Ts)
    return Error::make(ErrorKind::invalid_value, "the controller's Ts = ", controller.sample_time(),
                       " s differs from the simulation's Ts = ", options.Ts,
                       " s; build the controller with the simulation's control period");
  SimulationResult<N> out;
  allocate_record(options, n, out);
  Controller local = controller;
  std::visit([&](const auto& ref) { detail::run_loop(plant, local, ref, options, q0, qd0, out); }, reference);
  return out;
}

// One job of a batch: any controller type of the variant, its plant (an Arm, or any model
// simulate() takes, e.g. TwoLinkClosedForm), reference and options.
template <int N, class ControllerVariant, class Plant = Arm<N, double>>
struct SimulationJob {
  ControllerVariant controller;
  Plant plant;
  AnyReference<N> reference;
  SimulationOptions<N> options;
  JointVector<double, N> q0 = zero_vector<JointVector<double, N>>();  // empty (run-time count): zero
  JointVector<double, N> qd0 = zero_vector<JointVector<double, N>>();
};

// Runs every job on `threads` worker threads (0: all cores). Each job depends only on its
// own inputs and seed, so the results equal a serial run bit for bit.
template <int N, class ControllerVariant, class Plant = Arm<N, double>>
std::vector<Result<SimulationResult<N>>> simulate_batch(
    const std::vector<SimulationJob<N, ControllerVariant, Plant>>& jobs, unsigned threads = 0) {
  std::vector<std::optional<Result<SimulationResult<N>>>> slots(jobs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next.fetch_add(1); i < jobs.size(); i = next.fetch_add(1)) {
      const auto& job = jobs[i];
#if defined(__cpp_exceptions)
      try {  // a thread may not let std::bad_alloc escape: it would terminate the process
#endif
        slots[i].emplace(std::visit(
            [&](const auto& c) {
              return simulate(job.plant, c, job.reference, job.options, job.q0, job.qd0);
            },
            job.controller));
#if defined(__cpp_exceptions)
      } catch (const std::bad_alloc&) {
        slots[i].emplace(Error::make(ErrorKind::out_of_memory, "out of memory recording ",
                                     recorded_bytes(job.options), " bytes"));
      }
#endif
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, jobs.size()));
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  std::vector<Result<SimulationResult<N>>> results;
  results.reserve(jobs.size());
  for (auto& s : slots) results.push_back(std::move(*s));
  return results;
}

}  // namespace sim
}  // namespace fuzzyarm
