// The fuzzy engine's compile-time limits: the scratch space of evaluate() lives on the stack and is
// sized by them. Override with -D before including; validate() (validate.hpp) refuses a system
// beyond them with a clear error (ErrorKind::limit_exceeded).
#pragma once

#ifndef FUZZYARM_FUZZY_MAX_INPUTS
#define FUZZYARM_FUZZY_MAX_INPUTS 16
#endif
#ifndef FUZZYARM_FUZZY_MAX_OUTPUTS
#define FUZZYARM_FUZZY_MAX_OUTPUTS 8
#endif
#ifndef FUZZYARM_FUZZY_MAX_TERMS
#define FUZZYARM_FUZZY_MAX_TERMS 64  // per variable (rule tables use int8 indices)
#endif
#ifndef FUZZYARM_FUZZY_MAX_INPUT_TERMS
#define FUZZYARM_FUZZY_MAX_INPUT_TERMS 256  // summed over all inputs
#endif
#ifndef FUZZYARM_FUZZY_MAX_RULES
#define FUZZYARM_FUZZY_MAX_RULES 512
#endif
#ifndef FUZZYARM_FUZZY_MAX_BREAKPOINTS
#define FUZZYARM_FUZZY_MAX_BREAKPOINTS 512  // exact mode, per output
#endif
#ifndef FUZZYARM_FUZZY_MAX_RESOLUTION
#define FUZZYARM_FUZZY_MAX_RESOLUTION 100001
#endif
// The Einstein, Hamacher and nilpotent norms and the bounded/drastic ones as rule AND/OR
// double the engine's code (every norm pair is instantiated). Builds limited to 64 rules (firmware)
// leave them out unless this is set to 1; validate() then refuses them by name.
#ifndef FUZZYARM_FUZZY_ALL_NORMS
#if FUZZYARM_FUZZY_MAX_RULES > 64
#define FUZZYARM_FUZZY_ALL_NORMS 1
#else
#define FUZZYARM_FUZZY_ALL_NORMS 0
#endif
#endif

namespace fuzzyarm::fuzzy {

constexpr int kMaxInputs = FUZZYARM_FUZZY_MAX_INPUTS;
constexpr int kMaxOutputs = FUZZYARM_FUZZY_MAX_OUTPUTS;
constexpr int kMaxTerms = FUZZYARM_FUZZY_MAX_TERMS;
// Largest |range bound| or |term parameter|: products of two such values times the
// resolution (centroid sums, linear consequents) stay far below the double overflow, so a
// finite configuration never evaluates to NaN or inf.
constexpr double kMaxMagnitude = 1e100;
constexpr int kMaxInputTerms = FUZZYARM_FUZZY_MAX_INPUT_TERMS;
constexpr int kMaxRules = FUZZYARM_FUZZY_MAX_RULES;
constexpr int kMaxBreakpoints = FUZZYARM_FUZZY_MAX_BREAKPOINTS;
constexpr int kMaxResolution = FUZZYARM_FUZZY_MAX_RESOLUTION;
constexpr bool kAllNorms = FUZZYARM_FUZZY_ALL_NORMS != 0;
static_assert(kMaxTerms <= 127, "term indices are stored as int8");

}  // namespace fuzzyarm::fuzzy
