// The fuzzy engine (fuzzy::detail::evaluate_engine) is compiled once per scalar type, in
// fuzzy_engine_<scalar>.cpp, instead of in every binding file that evaluates a system
// (bind_fuzzy, bind_control and the simulation kernels; fuzzy/engine_instances.hpp says how).
// Include this file, not fuzzy/view.hpp alone, in those files.
#pragma once

#include <fuzzyarm/fuzzy/engine_instances.hpp>

FUZZYARM_FUZZY_EXTERN_ENGINE(double)
FUZZYARM_FUZZY_EXTERN_ENGINE(float)
FUZZYARM_FUZZY_EXTERN_ENGINE(Fixed)
