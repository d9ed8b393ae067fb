// The simulation kernels for 2 joints (sim_kernels.hpp).
#include "sim_kernels_impl.hpp"

namespace fuzzyarm_py {

template fuzzyarm::Result<fuzzyarm::sim::SimulationResult<2>> simulate_any<2>(
    const fuzzyarm::Arm<2, double>&, const AnyController<2>&, const fuzzyarm::sim::AnyReference<2>&,
    const fuzzyarm::sim::SimulationOptions<2>&, const Eigen::Matrix<double, 2, 1>&,
    const Eigen::Matrix<double, 2, 1>&);
template std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<2>>> simulate_batch_any<2>(
    const std::vector<fuzzyarm::sim::SimulationJob<2, AnyController<2>>>&, unsigned);

}  // namespace fuzzyarm_py
