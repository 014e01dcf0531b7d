#pragma once
// The answers of a scene run as JSON (the contract: every requested output, the model that served
// it, its error bound, the status) or as CSV (scalars only, one row per contact and load).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/evaluate_case.hpp"
#include "roughsphere/scenes/scene.hpp"

namespace roughsphere::scenes {

/// Keys in reading order (nlohmann::ordered_json): contact, load, model, bound, status, outputs.
nlohmann::ordered_json answers_to_json(const Scene& scene, const std::vector<CaseAnswer>& answers,
                               const std::string& envelope_source);

/// Refuses (std::invalid_argument) answers holding profiles: a CSV row has no room for them.
std::string answers_to_csv(const std::vector<CaseAnswer>& answers);

}  // namespace roughsphere::scenes
