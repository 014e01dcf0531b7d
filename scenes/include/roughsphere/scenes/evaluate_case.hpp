#pragma once
// Evaluates one contact at one load with one model, computing only the outputs asked for: the
// full model fills its radial profiles only when a profile or the real contact area fraction is
// requested, and no model runs that was not chosen. SolverCalls records what actually ran.
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/status.hpp"
#include "roughsphere/scenes/model_selector.hpp"
#include "roughsphere/scenes/scene.hpp"

namespace roughsphere::scenes {

struct SolverCalls {
  int hertz = 0, compact = 0, extended = 0, full = 0;
  bool full_profiles = false;  ///< FullModelOptions::profiles was set
};

struct RadialProfile {
  std::vector<double> r_m;
  std::vector<double> values;  ///< P (Pa), w_b (m) or A_r/A_a (dimensionless)
};

struct CaseAnswer {
  std::size_t contact_index = 0;
  std::string contact_name;
  double load_N = 0.0;
  double tolerance = 0.0;
  DimensionlessGroups groups;   ///< alpha, tau of the contact at this load
  double h = 0.0;               ///< effective hardness ratio (error_envelope.hpp)
  Selection selection;          ///< model, error bound, why
  SolveReport report;           ///< usable() only when the model's result is valid
  std::optional<double> a_L_m, P0_Pa, gamma, kappa_m, real_area_fraction;
  std::optional<RadialProfile> pressure_Pa, omega_b_m, real_area_ratio;
  SolverCalls calls;
};

/// Runs `selection.model` on the contact at `load_N`, filling only the requested outputs.
CaseAnswer evaluate_case(const SceneContact& contact, std::size_t contact_index, double load_N,
                         const Selection& selection);

/// The point of a contact at a load in the envelope's coordinates (alpha, tau, c2, h).
EnvelopePoint envelope_point(const ContactParameters& contact, const MicrohardnessParameters& hardness);

}  // namespace roughsphere::scenes
