#pragma once
// Figures that show the models themselves, as in the paper: pressure profiles (Figs. 3, 4),
// P0' against alpha with Greenwood-Tripp (Fig. 8).
#include "roughsphere/model/correlations.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/reports/plot.hpp"
#include "roughsphere/reports/report_data.hpp"

namespace roughsphere::reports {

/// Fig. 3: full-model pressure P(r) for several roughnesses at rho 25 mm, E' 112 GPa, F 50 N,
/// c1 6.27 GPa, c2 -0.23, with Hertz.
Plot pressure_profiles_fig3(const FullModelOptions& options);

/// Fig. 4: P/P0 against r/a_L from the full model at several alpha, each beside the compact
/// model's general profile (1 - xi^2)^gamma (Eq. 12) with its own gamma.
Plot normalised_profiles_fig4(const FullModelOptions& options, const CorrelationCoefficients& c);

/// Fig. 8: P0' against alpha: Greenwood-Tripp for mu = 4 and 17, the full plastic model, and
/// Eq. 17 at tau = 10, 100, 1000.
Plot p0_against_alpha_fig8(const FullModelOptions& options, const CorrelationCoefficients& c);

/// Speed against error on the mid-range case (rho 25 mm, E' 112 GPa, F 50 N, sigma 1 um,
/// c1 6.27 GPa, c2 -0.23): median wall time per solve and error against a fine-grid full model.
std::vector<SpeedRow> measure_speed_against_error(const CorrelationCoefficients& c);

}  // namespace roughsphere::reports
