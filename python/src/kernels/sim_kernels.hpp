// The closed-loop simulation of every bound controller, compiled once per joint count in
// sim_kernels_<N>.cpp (no pybind11 there; definitions in sim_kernels_impl.hpp), so that the binding glue of
// bind_simulator.cpp compiles in seconds and an edit to it does not recompile the loop.
#pragma once

#include <fuzzyarm/sim/simulator.hpp>
#include <vector>

#include "controllers.hpp"

namespace fuzzyarm_py {

// fuzzyarm::sim::simulate for whichever controller the variant holds.
template <int N>
fuzzyarm::Result<fuzzyarm::sim::SimulationResult<N>> simulate_any(
    const fuzzyarm::Arm<N, double>& plant, const AnyController<N>& controller,
    const fuzzyarm::sim::AnyReference<N>& reference, const fuzzyarm::sim::SimulationOptions<N>& options,
    const fuzzyarm::JointVector<double, N>& q0, const fuzzyarm::JointVector<double, N>& qd0);

// fuzzyarm::sim::simulate_batch over the variant (threads = 0: all cores).
template <int N>
std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<N>>> simulate_batch_any(
    const std::vector<fuzzyarm::sim::SimulationJob<N, AnyController<N>>>& jobs, unsigned threads);

}  // namespace fuzzyarm_py
