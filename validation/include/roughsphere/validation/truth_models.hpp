#pragma once
// The truth models `roughsphere datasets generate` can use, by name: the datasets library knows
// only the TruthModel signature; the binding of a set's specimen to the model library is here.
#include <map>
#include <string>

#include "roughsphere/datasets/generator.hpp"

namespace roughsphere::validation {

/// "compact" (Eqs. 17, 18, 20, 23; for test runs), "full" (the full numerical model, plastic
/// asperities, with the set's c1 and c2 or H_mic) and "greenwood-tripp" (elastic asperities, the
/// set's mu). A model refusing the specimen gives an unusable point with its message.
std::map<std::string, datasets::TruthModel> truth_models();

}  // namespace roughsphere::validation
