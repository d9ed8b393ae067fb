// The simulation kernels for 7 joints (sim_kernels.hpp).
#include "sim_kernels_impl.hpp"

namespace fuzzyarm_py {

template fuzzyarm::Result<fuzzyarm::sim::SimulationResult<7>> simulate_any<7>(
    const fuzzyarm::Arm<7, double>&, const AnyController<7>&, const fuzzyarm::sim::AnyReference<7>&,
    const fuzzyarm::sim::SimulationOptions<7>&, const Eigen::Matrix<double, 7, 1>&,
    const Eigen::Matrix<double, 7, 1>&);
template std::vector<fuzzyarm::Result<fuzzyarm::sim::SimulationResult<7>>> simulate_batch_any<7>(
    const std::vector<fuzzyarm::sim::SimulationJob<7, AnyController<7>>>&, unsigned);

}  // namespace fuzzyarm_py
