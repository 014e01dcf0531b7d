#pragma once

namespace roughsphere {
inline constexpr double pi = 3.141592653589793238462643383279502884;
inline constexpr double micrometre_m = 1e-6;  ///< d0 of Eq. 6 and the unit of Lambert-Fletcher
}  // namespace roughsphere
