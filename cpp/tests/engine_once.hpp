// The test files share one copy of the fuzzy engine per scalar type, compiled in
// fuzzy_engine_{double,float,fixed}.cpp (fuzzy/engine_instances.hpp): each copy is about 45 s of
// optimized compilation, and ten test files evaluate systems.
#pragma once

#include <fuzzyarm/fuzzy/engine_instances.hpp>

FUZZYARM_FUZZY_EXTERN_ENGINE(double)
FUZZYARM_FUZZY_EXTERN_ENGINE(float)
FUZZYARM_FUZZY_EXTERN_ENGINE(Fixed)
