#pragma once
// What `roughsphere fit` prints: the fit report as JSON (the contract) or as a readable table.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coefficients_file.hpp"
#include "roughsphere/fitting/fit_result.hpp"

namespace roughsphere::cli {

/// How standard errors are obtained; printed with every report.
inline constexpr const char* standard_errors_note =
    "standard errors: sqrt of the diagonal of ceres::Covariance (J^T J)^-1, scaled by the reduced "
    "chi-square 2*final_cost/(m-n)";

/// The note with --absolute-sigma (scipy's absolute_sigma=True).
inline constexpr const char* absolute_standard_errors_note =
    "standard errors: sqrt of the diagonal of ceres::Covariance (J^T J)^-1, not scaled "
    "(--absolute-sigma: the per-point uncertainties are absolute standard deviations)";

/// Which of the two notes applies to the report's fits.
const char* standard_errors_note_for(const fitting::FitReport& r);

/// |r| above which two fitted coefficients are reported as strongly correlated.
inline constexpr double strong_correlation = 0.99;

/// Pairs of fitted coefficients with |r| > strong_correlation, one line each:
/// "alt[1] and alt[2] (alternative radius correlation): r = -0.9987".
std::vector<std::string> strong_correlation_warnings(const fitting::FitReport& r);

/// The head every fit's JSON starts with (the correlation fits and the extended fit alike):
/// correlation, status, message, termination, iterations, points, residuals.
nlohmann::json fit_status_json(const std::string& correlation, const SolveReport& report,
                               const std::string& termination, int iterations, int points, int residuals);

nlohmann::json to_json(const fitting::FitResult& r);
nlohmann::json to_json(const fitting::FitReport& r);

/// The coefficients file for a report: coefficients, standard errors of fitted and derived
/// ones, and `provenance` (the caller adds data, sets, commit). Only usable fits (converged with
/// a covariance) contribute; the others keep their start values and are listed in
/// provenance.not_converged: one object per fit {correlation (fit_name), description, status,
/// termination, iterations, message, kept_at_start (the coefficient names left at their start)}.
CoefficientsFile coefficients_file_for(const fitting::FitReport& r);

/// A fit's name: its correlation ("eq17", "alt"), or for the joint fit of `all` the correlations
/// it fits ("eq17+eq18").
std::string fit_name(const fitting::FitResult& fit);

/// How each quantity's residuals were weighted, merged over the fits:
/// {"a_L_ratio": "per_point", "kappa_ratio": "none"} (only quantities with residuals).
nlohmann::json weights_json(const fitting::FitReport& r);
/// "weights: a_L_ratio per-point uncertainty, kappa_ratio none (unweighted)"
std::string weights_line(const nlohmann::json& weights);

/// A human-readable table of every fit in the report.
std::string to_table(const fitting::FitReport& r);

}  // namespace roughsphere::cli
