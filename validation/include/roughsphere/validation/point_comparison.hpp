#pragma once
// Per-point comparison of a model with a data set, in the terms of ASME V&V 20 (2009, sec. 1-5):
// the simulation value S, the datum D, the comparison error E = S - D, and the standard
// uncertainties of the datum u_D (the set's per-point reading uncertainty), of the simulation
// from its inputs u_input (the set's [uncertainty] table propagated to first order, GUM) and from
// its numerics u_num (the full model's grid convergence, grid_convergence.hpp; 0 for the closed
// forms Hertz and compact), and u_val = sqrt(u_num^2 + u_input^2 + u_D^2).
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/datasets/dataset.hpp"
#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/validation/quantity.hpp"

namespace roughsphere::validation {

/// The coverage factor of the intervals and of the per-point test (about 95 %).
inline constexpr double coverage_factor = 2.0;

struct Options {
  CorrelationCoefficients coefficients{};
  FullModelOptions full{};
  /// Propagate the sets' input uncertainties (u_input) and estimate the full model's u_num.
  bool uncertainties = true;
  /// Called once per set with "set i of n: name" (for progress on a terminal); may be empty.
  std::function<void(const std::string&)> progress;
};

/// One input's part of a point's u_input: the signed first-order effect dS/dx u_x (m).
struct InputEffect {
  std::string key;  ///< the metadata's key: sigma, m, rho, E1, ..., c1, c2, H_mic, mu, load
  double effect_m = 0.0;
};

struct PointComparison {
  double load_N = 0.0, alpha = 0.0, tau = 0.0;
  double hertz_m = 0.0;  ///< a_H or kappa_H at the point (m), for normalised plots
  double D_m = 0.0;      ///< the datum (m)
  double S_m = 0.0;      ///< the model's value (m); NaN when not solved
  bool solved = false;   ///< the model returned a usable result
  std::string unsolved_reason;  ///< "" when solved; else the status (not_converged, ...) or not_finite
  double u_D_m = 0.0;    ///< standard uncertainty of the reading (m); 0 when the set gives none
  std::optional<double> u_input_m;  ///< nullopt: unknown (the set does not state every input's)
  std::optional<double> u_num_m;    ///< nullopt: the grid convergence could not be estimated
  std::vector<InputEffect> input_effects;  ///< per input with a non-zero uncertainty

  double E_m() const { return S_m - D_m; }
  /// E / D (dimensionless).
  double E_rel() const { return (S_m - D_m) / D_m; }
  /// sqrt(u_num^2 + u_input^2 + u_D^2), the unknown parts left out (m).
  double u_val_m() const;
  /// u_input and u_num are both known.
  bool u_val_complete() const { return u_input_m.has_value() && u_num_m.has_value(); }
  /// Solved and |E| <= 2 u_val.
  bool within() const { return solved && std::abs(S_m - D_m) <= coverage_factor * u_val_m(); }
};

/// One model against one measured quantity of one set.
struct ModelComparison {
  std::string set;
  std::string model;  ///< hertz | compact | extended | full | gt
  Quantity quantity = Quantity::contact_radius;
  bool synthetic = false;
  /// The inputs whose uncertainty the set does not state (u_input unknown when not empty).
  std::vector<std::string> unknown_inputs;
  std::vector<PointComparison> points;
};

/// The models a set is run through, in this order: hertz, compact, extended and full (when the set
/// gives a microhardness), gt (when it gives mu). The extended model's u_input is unknown (the
/// propagation does not cover it); its u_num is 0 (a closed form).
std::vector<std::string> models_for(const datasets::DataSet& set);

/// Every model of models_for() against every quantity the set measures (radius first), point by
/// point. Points a model cannot solve are kept with solved = false.
std::vector<ModelComparison> compare_set(const datasets::DataSet& set, const Options& options);

}  // namespace roughsphere::validation
