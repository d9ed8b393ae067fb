// Definitions of sim_kernels.hpp, included only by sim_kernels_<N>.cpp.
#pragma once

#include "sim_kernels.hpp"

namespace fuzzyarm_py {

template <int N>
fuzzyarm::Result<fuzzyarm::sim::SimulationResult<N>> simulate_any(
    const fuzzyarm::Arm<N, double>& plant, const AnyController<N>& controller,
    const fuzzyarm::sim::AnyReference<N>& reference, const fuzzyarm::sim::SimulationOptions<N>& options,
    const fuzzyarm::JointVector<double, N>& q0, const fuzzyarm::JointVector<double, N>& qd0) {
  return std::visit(
      [&](const auto& c) { return fuzzyarm::sim::simulate(plant, c, reference, options, q0, qd0); },
      controller);
}

template <int N>
std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<N>>> simulate_batch_any(
    const std::vector<fuzzyarm::sim::SimulationJob<N, AnyController<N>>>& jobs, unsigned threads) {
  return fuzzyarm::sim::simulate_batch<N, AnyController<N>>(jobs, threads);
}

}  // namespace fuzzyarm_py
