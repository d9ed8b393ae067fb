// Compiling the fuzzy engine once in a program of several files. The engine's entry,
// fuzzy::detail::evaluate_engine<S> (evaluate.hpp), is about 0.9 MB of code and 45 s of -O3 per
// scalar type, and by default every file that evaluates a system compiles its own copy. To
// compile it once: in one .cpp file, FUZZYARM_FUZZY_INSTANTIATE_ENGINE(double) (one line per
// scalar type you use: double, float, Fixed); in every file that evaluates systems, or in a
// header they share, FUZZYARM_FUZZY_EXTERN_ENGINE(double) after including this file. Results
// are the same, and so is the speed (measured in the extension: evaluate_batch +0.6 % instructions).
// Use the same FUZZYARM_FUZZY_* limits in every file, as always.
#pragma once

#include "fuzzyarm/fuzzy/view.hpp"

#define FUZZYARM_FUZZY_EXTERN_ENGINE(S)                                                       \
  namespace fuzzyarm::fuzzy::detail {                                                         \
  extern template EvalReport evaluate_engine<S>(const SystemView<S>&, const S*, S*) noexcept; \
  }

#define FUZZYARM_FUZZY_INSTANTIATE_ENGINE(S)                                           \
  namespace fuzzyarm::fuzzy::detail {                                                  \
  template EvalReport evaluate_engine<S>(const SystemView<S>&, const S*, S*) noexcept; \
  }
