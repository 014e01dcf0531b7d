#include "roughsphere/scenes/outputs.hpp"

namespace roughsphere::scenes {

namespace {
constexpr std::string_view names[output_count] = {
    "a_L", "P0", "gamma", "kappa", "pressure_profile", "bulk_deformation_profile", "real_area_fraction"};
}

std::string_view output_name(Output o) { return names[static_cast<int>(o)]; }

std::optional<Output> output_from_name(std::string_view name) {
  for (int i = 0; i < output_count; ++i)
    if (names[i] == name) return static_cast<Output>(i);
  return std::nullopt;
}

std::string output_names() {
  std::string s;
  for (const auto n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace roughsphere::scenes
