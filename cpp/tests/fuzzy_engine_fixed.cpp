// The test binaries' fuzzy engine for Fixed (engine_once.hpp): one scalar type per file, so that a
// parallel build compiles the three copies side by side (each is the longest file of a sanitizer build).
#include <fuzzyarm/fuzzy/engine_instances.hpp>

FUZZYARM_FUZZY_INSTANTIATE_ENGINE(Fixed)
