// fuzzyarm.fuzzy.BasisExpansion as the bindings hold it (shared by bind_basis and bind_control,
// so an expansion fitted in Python can be a controller's fuzzy term).
#pragma once

#include <fuzzyarm/fuzzy/basis.hpp>
#include <vector>

namespace fuzzyarm_py {

struct PyBasis {
  std::vector<fuzzyarm::fuzzy::BasisAxis> axes;
  fuzzyarm::fuzzy::BasisExpansion<double> basis;
};

}  // namespace fuzzyarm_py
