// The simulation kernels for 6 joints (sim_kernels.hpp).
#include "sim_kernels_impl.hpp"

namespace fuzzyarm_py {

template fuzzyarm::Result<fuzzyarm::sim::SimulationResult<6>> simulate_any<6>(
    const fuzzyarm::Arm<6, double>&, const AnyController<6>&, const fuzzyarm::sim::AnyReference<6>&,
    const fuzzyarm::sim::SimulationOptions<6>&, const Eigen::Matrix<double, 6, 1>&,
    const Eigen::Matrix<double, 6, 1>&);
template std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<6>>> simulate_batch_any<6>(
    const std::vector<fuzzyarm::sim::SimulationJob<6, AnyController<6>>>&, unsigned);

}  // namespace fuzzyarm_py
