#pragma once
// The truth models `roughsphere datasets generate` can use, by name. The datasets library knows
// only the TruthModel signature; the bindings to the model library live here.
#include <map>
#include <string>

#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/datasets/generator.hpp"
#include "roughsphere/model/contact.hpp"

namespace roughsphere::cli {

/// The contact of one point of a data set: E' from Eq. 1, the set's rho, sigma and m, the load.
ContactParameters contact_of(const datasets::DataSet& set, double load_N);

/// Available truth models: "compact" (Eqs. 17, 18, 20, 23; for test runs), "full" (the full
/// numerical model, plastic asperities) and "greenwood-tripp" (elastic asperities).
std::map<std::string, datasets::TruthModel> datasets_truth_models();

}  // namespace roughsphere::cli
