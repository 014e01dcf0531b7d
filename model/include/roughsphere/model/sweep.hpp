#pragma once
// A parallel sweep of the full plastic model (CMY asperities) over a grid of the dimensionless
// inputs alpha, tau, c2 and c1/E'. Cases are independent; each is solved by exactly the same code
// whatever the thread count, so the records are identical for 1 or many threads (only the
// diagnostics' wall time differs). Output order is the input order.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "roughsphere/model/contact.hpp"
#include "roughsphere/model/full_model.hpp"

namespace roughsphere {

struct SweepCase {
  double alpha = 0.0;           ///< roughness parameter (Eq. 4)
  double tau = 0.0;             ///< rho / a_H (Eq. 16)
  double c2 = 0.0;              ///< microhardness exponent, in (-1, 0]
  double c1_over_Eprime = 0.0;  ///< c1 / E' (for c2 = 0 this is H_mic / E')
};

/// The axes of a grid sweep; the cases are their Cartesian product, alpha varying slowest and
/// c1/E' fastest.
struct SweepGrid {
  std::vector<double> alpha, tau, c2, c1_over_Eprime;
};
std::vector<SweepCase> sweep_cases(const SweepGrid& grid);

struct SweepOptions {
  /// The dimensional frame that turns (alpha, tau) into a contact: rho and E' fixed, then
  /// a_H = rho / tau, F = 4 E' a_H^3 / (3 rho), sigma = alpha rho / tau^2, and the slope from
  /// Lambert-Fletcher (the microhardness depends on sigma/m in micrometres, so the frame matters
  /// when c2 != 0).
  double rho_m = 0.025;
  double Eprime_Pa = 112e9;
  FullModelOptions model{};  ///< profiles are never computed in a sweep
  int threads = 0;           ///< 0 = std::thread::hardware_concurrency()
  /// Called after each finished case with (cases done, total), from worker threads but never
  /// concurrently. Keep it cheap.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepRecord {
  SweepCase inputs;
  ContactParameters contact;  ///< the contact solved (SI)
  FullModelResult result;     ///< report.status and report.message say what happened
};

/// The contact of a case in a frame (may fail validate(): sigma too large for rho, ...).
ContactParameters sweep_contact(const SweepCase& c, const SweepOptions& options);

/// Solves every case. A case whose contact or hardness is invalid is recorded with status
/// outside_validity and the validation message; it never aborts the sweep.
std::vector<SweepRecord> run_sweep(const std::vector<SweepCase>& cases, const SweepOptions& options);

}  // namespace roughsphere
