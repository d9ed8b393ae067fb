// The fuzzy engine of the test binary, once per scalar type (engine_once.hpp).
#include <fuzzyarm/fuzzy/engine_instances.hpp>

FUZZYARM_FUZZY_INSTANTIATE_ENGINE(double)
FUZZYARM_FUZZY_INSTANTIATE_ENGINE(float)
FUZZYARM_FUZZY_INSTANTIATE_ENGINE(Fixed)
