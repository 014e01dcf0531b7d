#pragma once
// Refitting the compact model's correlations (Eqs. 17, 18, 20, the alternative radius
// correlation) with Ceres: automatic derivatives through the templates of
// roughsphere/model/correlations.hpp, relative residuals, covariance scaled by the reduced
// chi-square.
#include "roughsphere/fitting/fit_options.hpp"
#include "roughsphere/fitting/fit_points.hpp"
#include "roughsphere/fitting/fit_result.hpp"

namespace roughsphere::fitting {

/// Fits options.correlation to the table.
///
/// Residuals: for every point and every observed quantity that depends on a fitted coefficient,
/// r = (predicted / observed - 1) / u, u the point's relative uncertainty (1 when none). The
/// predictions of a_L' and w_b'(1) use the point's own observed P0' where it has one (the
/// paper's procedure on the full-model sweep), and Eq. 17 from (alpha, tau) where it does not
/// (measurement sets); kappa' always comes through the chain Eq. 17 (or observed P0') ->
/// Eq. 18 (or alt) -> Eq. 20 -> Eq. 24, never from a measured a_L'.
///
/// `CorrelationKind::eq20` with an empty table fits against Eq. 19's quadrature
/// (options.quadrature); so does `all` when the table has no edge deformation.
///
/// Throws InvalidInput (message names the point, quantity and value) on NaN or out-of-range
/// values, too few residuals (m <= n), all points at one alpha or one tau (Eq. 17, alt), too few
/// distinct P0' (Eqs. 18, 20), an empty Eq. 18 branch, or uncertainty given for only some points.
/// Non-convergence is not an exception: it is the status of the FitResult.
FitReport fit_correlations(const FitTable& table, const FitOptions& options);

/// Eq. 19's quadrature as a table: for each P0' of the sweep, a_L' from Eq. 18 (coefficients and
/// branch point of `c`), gamma from Eq. 13, omega_b_edge_ratio = w_b'(1). Throws InvalidInput on
/// a bad sweep, or when a gamma leaves Eq. 19's range [0, 50].
FitTable quadrature_edge_points(const CorrelationCoefficients& c, const QuadratureSweep& sweep);

}  // namespace roughsphere::fitting
