// fuzzyarm.fuzzy.System as the bindings hold it (shared by bind_fuzzy and bind_control, so a
// Python-built or .fis-loaded system can be given to a controller).
#pragma once

#include <fuzzyarm/fuzzy/system.hpp>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "kernels/fuzzy_engine.hpp"

namespace fuzzyarm_py {
namespace fz = fuzzyarm::fuzzy;

// A mutable spec with lazily compiled systems for each scalar type. Thread safety: the
// compiled systems are immutable and shared (copy-on-write). A builder call (under the GIL)
// drops this holder's pointers; a running evaluate_batch (GIL released) keeps its own
// shared_ptr, so the tables it reads live until it ends.
class PySystem {
 public:
  fz::SystemSpec spec;

  void touch() {
    d_.reset();
    f_.reset();
    x_.reset();
  }
  std::shared_ptr<const fz::System<double>> shared_d() { return compiled(d_); }
  std::shared_ptr<const fz::System<float>> shared_f() { return compiled(f_); }
  std::shared_ptr<const fz::System<fz::Fixed>> shared_x() { return compiled(x_); }
  const fz::System<double>& sys_d() { return *shared_d(); }
  const fz::System<float>& sys_f() { return *shared_f(); }
  const fz::System<fz::Fixed>& sys_x() { return *shared_x(); }

  fz::VariableSpec& var(const std::string& name) {
    const int i = spec.find_input(name);
    if (i >= 0) return spec.inputs[i];
    const int o = spec.find_output(name);
    if (o >= 0) return spec.outputs[o];
    throw py::value_error("no variable named '" + name + "'");
  }

 private:
  template <class S>
  std::shared_ptr<const fz::System<S>> compiled(std::shared_ptr<const fz::System<S>>& slot) {
    if (!slot) slot = std::make_shared<const fz::System<S>>(unwrap(fz::compile<S>(spec)));
    return slot;
  }
  std::shared_ptr<const fz::System<double>> d_;
  std::shared_ptr<const fz::System<float>> f_;
  std::shared_ptr<const fz::System<fz::Fixed>> x_;
};

}  // namespace fuzzyarm_py
