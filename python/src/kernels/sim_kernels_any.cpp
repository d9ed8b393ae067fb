// The simulation kernels for a run-time joint count, 1 to kMaxJoints (sim_kernels.hpp): one
// instantiation serves every count the fixed ones (2, 6, 7) do not.
#include "sim_kernels_impl.hpp"

namespace fuzzyarm_py {

using fuzzyarm::kAnyJoints;
template fuzzyarm::Result<fuzzyarm::sim::SimulationResult<kAnyJoints>> simulate_any<kAnyJoints>(
    const fuzzyarm::Arm<kAnyJoints, double>&, const AnyController<kAnyJoints>&,
    const fuzzyarm::sim::AnyReference<kAnyJoints>&, const fuzzyarm::sim::SimulationOptions<kAnyJoints>&,
    const fuzzyarm::JointVector<double, kAnyJoints>&, const fuzzyarm::JointVector<double, kAnyJoints>&);
template std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<kAnyJoints>>>
simulate_batch_any<kAnyJoints>(
    const std::vector<fuzzyarm::sim::SimulationJob<kAnyJoints, AnyController<kAnyJoints>>>&, unsigned);

}  // namespace fuzzyarm_py
