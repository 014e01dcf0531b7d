#pragma once
// The measured error of the cheap models against the full model, for model selection.
//
// Each row is one case of a full-model sweep: its coordinates and, for Hertz, for the compact
// model (Eqs. 17, 18, 20, 24 with the paper's coefficients) and for the extended model
// (docs/extended-model.md, shipped coefficients), the relative difference from the full model in
// each scalar output (P0, a_L, gamma, kappa); NaN where the full model did not converge or the
// closed form is outside its range (compact: P0' < 0.01; extended: its fitted envelope).
//
// Coordinates. The full plastic model depends on the contact only through alpha, tau, c2 and the
// effective hardness ratio h = c1 (4 sigma / (m d0))^c2 / E': the asperity pressure is
// P = (h E' / 2) erfcx(lambda)^c2 erfc(lambda) (cmy_plastic_law.hpp, d0 = 1 um), and nothing else
// in the solver sees sigma / m. So a sweep run in one dimensional frame serves every contact with
// the same (alpha, tau, c2, h).
//
// Lookup is conservative: for a contact, the bracketing grid values of alpha, tau and c2 are
// found (2 x 2 x 2 grid nodes), and at each node the two rows whose h brackets the contact's h
// (the sweep's c1/E' axis); the bound is the largest error over those 16 rows, plus the
// reference sweep's own tolerance. Outside the grid in any coordinate, or if any of the 16 rows
// lacks a measurement, there is no bound: the model is not chosen. Between grid nodes the error
// may still peak higher than at the nodes; the scenes tests check the bound on contacts between
// the nodes.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/scenes/outputs.hpp"

namespace roughsphere::scenes {

/// In order of cost: the selector tries them from the cheapest.
enum class Model { hertz, compact, extended, full };
std::string_view model_name(Model m);
/// The model named `name` (as model_name spells it), or nullopt.
std::optional<Model> model_from_name(std::string_view name);

struct EnvelopeRow {
  double alpha = 0, tau = 0, c2 = 0, c1_over_Eprime = 0;
  double h = 0;  ///< c1 (4 sigma / (m d0))^c2 / E' of the sweep's contact
  /// |model / full - 1| per scalar output (index = Output: a_L, P0, gamma, kappa); NaN = none,
  /// also by default: a row that does not measure a model gives it no bound (a zero would be a
  /// perfect score).
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  std::array<double, scalar_output_count> hertz_error{none, none, none, none}, compact_error{none, none, none, none},
      extended_error{none, none, none, none};
};

struct EnvelopePoint {
  double alpha = 0, tau = 0, c2 = 0, h = 0;
};

class ErrorEnvelope {
 public:
  std::string source;                 ///< the sweep it came from
  std::string grid;                   ///< the sweep's grid description
  double reference_tolerance = 1e-3;  ///< the sweep's full-model tolerance, added to every bound
  std::vector<EnvelopeRow> rows;

  /// Builds the grid index; call after filling rows (read_envelope and envelope_from_sweep do).
  void index();

  /// The error bound of Hertz, the compact or the extended model at `p` for the scalar outputs in `outputs`
  /// (profiles are ignored here), or nullopt when the data cannot bound it.
  std::optional<double> bound(Model m, const EnvelopePoint& p, const OutputSet& outputs) const;

 private:
  std::vector<double> alpha_, tau_, c2_;
  std::vector<std::vector<std::size_t>> node_rows_;  ///< rows per (alpha, tau, c2) node, by h
  std::size_t node(std::size_t i, std::size_t j, std::size_t k) const {
    return (i * tau_.size() + j) * c2_.size() + k;
  }
};

/// The effective hardness ratio h of a contact (see above).
double effective_hardness_ratio(double c1_Pa, double c2, double sigma_m, double slope, double Eprime_Pa);

/// Measures Hertz, the compact and the extended model against every row of a full-model sweep table.
ErrorEnvelope envelope_from_sweep(const datasets::SweepTable& sweep, const std::string& source);

/// JSON text (schema "roughsphere-scene-envelope", version 2: 17 columns, the extended model's
/// four after the compact model's), errors rounded UP to 3 digits.
std::string envelope_to_json(const ErrorEnvelope& e);
/// Reads the JSON written by envelope_to_json (version 1 files, without the extended model's
/// columns, read with no extended measurement); throws std::runtime_error naming the file.
ErrorEnvelope read_envelope(const std::string& path);

}  // namespace roughsphere::scenes
