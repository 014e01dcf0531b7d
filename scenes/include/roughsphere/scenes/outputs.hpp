#pragma once
// The quantities a scene can ask for, as a small bit set. Scalars (a_L, P0, gamma, kappa) have
// measured error bounds for every model in the envelope data; profiles and the real contact
// area fraction come from the full model only (see README: the compact model has no w_b profile
// beyond a_L, and no model's profile error against the full model has been measured).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace roughsphere::scenes {

enum class Output : std::uint8_t {
  a_L = 0,                   ///< contact radius a_L (m)
  P0 = 1,                    ///< maximum pressure P0 (Pa)
  gamma = 2,                 ///< exponent of the general profile (Eq. 13)
  kappa = 3,                 ///< compliance kappa (Eq. 23) (m)
  pressure_profile = 4,      ///< P(r) at the full model's nodes
  bulk_deformation_profile = 5,  ///< w_b(r) at the full model's nodes
  real_area_fraction = 6,    ///< A_r / (pi a_L^2) and A_r/A_a(r) (full model, plastic asperities)
};
inline constexpr int output_count = 7;
inline constexpr int scalar_output_count = 4;  ///< a_L, P0, gamma, kappa: the envelope's outputs

/// Scene spelling: "a_L", "P0", "gamma", "kappa", "pressure_profile", "bulk_deformation_profile",
/// "real_area_fraction".
std::string_view output_name(Output o);
std::optional<Output> output_from_name(std::string_view name);
std::string output_names();  ///< the accepted spellings, comma separated

class OutputSet {
 public:
  OutputSet() = default;
  void add(Output o) { bits_ |= bit(o); }
  bool has(Output o) const { return (bits_ & bit(o)) != 0; }
  bool empty() const { return bits_ == 0; }
  /// True if any output needs the full model's radial profiles.
  bool needs_profiles() const {
    return has(Output::pressure_profile) || has(Output::bulk_deformation_profile) ||
           has(Output::real_area_fraction);
  }
  static OutputSet scalars() {
    OutputSet s;
    for (int i = 0; i < scalar_output_count; ++i) s.add(static_cast<Output>(i));
    return s;
  }

 private:
  static std::uint8_t bit(Output o) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(o)); }
  std::uint8_t bits_ = 0;
};

}  // namespace roughsphere::scenes
