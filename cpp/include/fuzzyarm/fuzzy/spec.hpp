// The description of a fuzzy system (host side, configuration time): variables, terms, rules,
// operators. validate() checks it once; compile<S>() (system.hpp) turns it into flat tables.
// One header a concern, all included here:
//   limits.hpp       the compile-time limits (FUZZYARM_FUZZY_MAX_*)
//   names.hpp        the operator and setting enums, their names and parsers of those names
//   system_spec.hpp  the data: TermSpec, VariableSpec, RuleSpec (with hedges), SystemSpec
//   rule_text.hpp    a rule in words (SystemSpec::add_rule)
//   validate.hpp     validate_term, validate
// text.hpp holds the text helpers the rule parser and the .fis reader (fis.hpp) share.
#pragma once

#include "fuzzyarm/fuzzy/limits.hpp"
#include "fuzzyarm/fuzzy/names.hpp"
#include "fuzzyarm/fuzzy/rule_text.hpp"
#include "fuzzyarm/fuzzy/system_spec.hpp"
#include "fuzzyarm/fuzzy/validate.hpp"
