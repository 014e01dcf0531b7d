#pragma once
// The input-uncertainty problem of one point of a data set: the set's inputs with the standard
// uncertainties of its [uncertainty] table (DataSet::input_uncertainty), in the names of the model
// library's propagation (uncertainty.hpp). Nothing is invented: an input the model uses whose
// uncertainty the set does not state makes u_input unknown for that model.
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/model/uncertainty.hpp"

namespace roughsphere::validation {

/// The metadata keys of the inputs `model` uses for this set (e.g. {"rho", "E1", "nu1", "E2",
/// "nu2", "sigma", "m", "load"} for the compact model of a set giving the bodies' moduli).
std::vector<std::string> input_keys(const datasets::DataSet& set, uncertainty::Model model);

/// Of those, the keys whose uncertainty the set does not state (all of them when the set has no
/// [uncertainty] table). Empty: u_input can be computed.
std::vector<std::string> unknown_input_keys(const datasets::DataSet& set, uncertainty::Model model);

/// The problem of the point at `load_N` for `model`, every input with its stated uncertainty
/// (absolute, SI). nullopt when some uncertainty is unknown (unknown_input_keys not empty).
std::optional<uncertainty::Problem> input_problem(const datasets::DataSet& set, uncertainty::Model model,
                                                  double load_N);

/// The metadata key of a propagation input name ("F" -> "load", "Hmic" -> "H_mic", else itself).
std::string metadata_key(const std::string& input_name);

}  // namespace roughsphere::validation
