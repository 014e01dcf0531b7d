#pragma once
// Everything a validation report shows, gathered before anything is written: the writers
// (JSON, Markdown, JUnit, HTML) only format it.
#include <string>
#include <vector>

#include "roughsphere/reports/comparison.hpp"
#include "roughsphere/reports/gates.hpp"
#include "roughsphere/reports/paper_claims.hpp"

namespace roughsphere::reports {

struct SetInfo {
  std::string name, title, source, file;
  bool synthetic = false;
  bool shipped = false;  ///< read from the shipped data folder (datasets/data)
  std::size_t points = 0;
  bool has_contact_radius = false, has_compliance = false, has_greenwood_tripp = false;
  double alpha_min = 0, alpha_max = 0, tau_min = 0, tau_max = 0;
};

/// The (alpha, tau) map of the compact model's error against the full model, from the sweep.
struct EnvelopePoint {
  double alpha = 0, tau = 0;
  double P0_error = 0, a_L_error = 0;  ///< relative, compact vs full (signed)
  bool full_converged = false;
};
struct Envelope {
  std::string source;  ///< the sweep file and its c1, c2
  double c2 = 0, c1_over_Eprime = 0;  ///< the slice
  std::vector<EnvelopePoint> points;
  double max_error = 0, max_error_alpha = 0, max_error_tau = 0;
  std::string claim;  ///< where the paper's 4.5 % holds, in words
};

/// Speed against error: one row per model (and grid size for the full model).
struct SpeedRow {
  std::string model;   ///< hertz | compact | gt | full
  int nodes = 0;       ///< grid size (0 for closed forms)
  double median_seconds = 0;
  double error_P0 = 0, error_a_L = 0;  ///< relative, against the grid-converged full model
};

struct ReportData {
  std::string generator;     ///< "roughsphere <version> (<commit>)"
  std::string started_utc;   ///< when the run started, ISO 8601 UTC ("2026-12-16T14:05:09Z")
  double elapsed_seconds = 0;  ///< wall time of the run (reading, models, gates, figures)
  std::string coefficients;  ///< "paper defaults" or the coefficients file
  std::vector<SetInfo> sets;
  std::vector<Comparison> comparisons;  ///< per set and pooled ("all")
  std::vector<GateOutcome> gates;
  Envelope envelope;                ///< the paper's slice (c2 = -0.23, c1/E' = 0.056): claim, envelope.csv
  std::vector<Envelope> envelope_panels;  ///< every c2 of the sweep at that c1/E', for the maps
  std::vector<SpeedRow> speed;
  std::vector<PaperClaim> paper_claims;  ///< the paper's claims as measured (paper_claims.hpp)
  std::vector<std::string> notes;  ///< warnings and findings to show first
  bool all_gates_passed() const {
    for (const GateOutcome& g : gates)
      if (!g.passed) return false;
    return true;
  }
};

}  // namespace roughsphere::reports
