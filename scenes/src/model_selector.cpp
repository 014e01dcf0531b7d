#include "roughsphere/scenes/model_selector.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "roughsphere/scenes/scene.hpp"

namespace roughsphere::scenes {

double full_model_tolerance(double tolerance) { return std::max(smallest_tolerance, std::min(tolerance, 1e-3)); }

Selection select_model(const ErrorEnvelope& envelope, const EnvelopePoint& point, const OutputSet& outputs,
                       double tolerance, bool smooth, std::optional<Model> forced) {
  const double full_tol = full_model_tolerance(tolerance);
  auto full = [&](std::string note) { return Selection{Model::full, full_tol, std::move(note)}; };
  if (smooth && !outputs.needs_profiles() && (!forced || *forced == Model::hertz))
    return {Model::hertz, 0.0, "smooth surfaces (sigma = 0): Hertz is the exact solution"};
  if (forced) {
    if (*forced == Model::full) return full("forced (--model full); bound = the full model's grid tolerance");
    const auto b = envelope.bound(*forced, point, outputs);
    return {*forced, b,
            b ? "forced (--model " + std::string(model_name(*forced)) + "); bound from the envelope data"
              : "forced (--model " + std::string(model_name(*forced)) + "); no measured bound at this contact"};
  }
  if (outputs.needs_profiles()) return full("profiles and the real contact area fraction come from the full model only");
  for (Model m : {Model::hertz, Model::compact, Model::extended}) {
    const auto b = envelope.bound(m, point, outputs);
    if (b && *b <= tolerance)
      return {m, b, fmt::format("measured bound {:.3g} <= tolerance {:.3g}", *b, tolerance)};
  }
  // Why no closed form serves: the best bound measured here, or none at all.
  std::optional<std::pair<Model, double>> best;
  for (Model m : {Model::compact, Model::extended})
    if (const auto b = envelope.bound(m, point, outputs); b && (!best || *b < best->second)) best = {{m, *b}};
  return full(best ? fmt::format("{} model's measured bound {:.3g} > tolerance {:.3g}", model_name(best->first),
                                 best->second, tolerance)
                   : std::string("outside the envelope data (or the full model did not converge there): no measured bound for a cheaper model"));
}

}  // namespace roughsphere::scenes
