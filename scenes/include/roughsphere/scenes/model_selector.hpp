#pragma once
// Picks the cheapest model whose measured error bound is within a contact's tolerance:
// Hertz, then the compact model, then the extended model, then the full model (whose bound is its
// own grid tolerance).
#include <optional>
#include <string>

#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/outputs.hpp"

namespace roughsphere::scenes {

struct Selection {
  Model model = Model::full;
  std::optional<double> error_bound;  ///< relative, against the full model; none = not measured
  std::string note;                   ///< why this model
};

/// The full model's grid tolerance for a requested tolerance: min(tolerance, 1e-3), the accuracy
/// of the reference sweep the envelope was measured against, so that a full-model answer is never
/// coarser than the reference. At least smallest_tolerance.
double full_model_tolerance(double tolerance);

/// Automatic choice (forced = nullopt) or the forced model with the bound it carries there.
/// `smooth` (sigma = 0): Hertz is the exact answer, bound 0. Profiles and the real contact area
/// fraction are given by the full model only, so they force it.
Selection select_model(const ErrorEnvelope& envelope, const EnvelopePoint& point, const OutputSet& outputs,
                       double tolerance, bool smooth, std::optional<Model> forced = std::nullopt);

}  // namespace roughsphere::scenes
