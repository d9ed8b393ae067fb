// The controller types the extension binds, and the variant a batch simulation takes (their
// fuzzy engine is compiled once, in fuzzy_engine_*.cpp).
#pragma once

#include <fuzzyarm/control/computed_torque.hpp>
#include <fuzzyarm/control/fuzzy_pd_gravity.hpp>
#include <fuzzyarm/control/modified_pd_gravity.hpp>
#include <fuzzyarm/control/pd_gravity.hpp>
#include <fuzzyarm/control/pid.hpp>
#include <variant>

#include "fuzzy_engine.hpp"

namespace fuzzyarm_py {

template <int N>
using AnyController = std::variant<fuzzyarm::PID<N>, fuzzyarm::PDGravity<N>, fuzzyarm::ComputedTorque<N>,
                                   fuzzyarm::ModifiedPDGravity<N>, fuzzyarm::FuzzyPDGravity<N>>;

}  // namespace fuzzyarm_py
