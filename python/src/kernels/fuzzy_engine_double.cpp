// The fuzzy engine for double, compiled here once (see fuzzy_engine.hpp).
#include <fuzzyarm/fuzzy/engine_instances.hpp>

FUZZYARM_FUZZY_INSTANTIATE_ENGINE(double)
