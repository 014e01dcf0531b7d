#pragma once
// Shared by the scenes tests: the shipped materials table and envelope data, scene files written
// to a temporary folder, and a deterministic spread of contacts over alpha and tau.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "../datasets/temp_dir.hpp"
#include "roughsphere/model/contact.hpp"
#include "roughsphere/scenes/error_envelope.hpp"
#include "roughsphere/scenes/materials.hpp"
#include "roughsphere/scenes/scene.hpp"
#include "../test_paths.hpp"

namespace roughsphere::test {

inline std::string shipped(const std::string& name) { return std::string(roughsphere::test::source_dir()) + "/scenes/" + name; }

inline const scenes::MaterialTable& shipped_materials() {
  static const scenes::MaterialTable t = scenes::read_material_table(shipped("materials.toml"));
  return t;
}

inline const scenes::ErrorEnvelope& shipped_envelope() {
  static const scenes::ErrorEnvelope e = scenes::read_envelope(shipped("envelope.json"));
  return e;
}

/// 0 <= u < 1 from a 64-bit linear congruential generator (Knuth's MMIX constants): the same
/// sequence on every platform, unlike std::uniform_real_distribution.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : s_(seed) {}
  double next() {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s_ >> 11) * (1.0 / 9007199254740992.0);
  }

 private:
  std::uint64_t s_;
};

/// A contact with given alpha and tau in a frame rho = 10 mm, E' = 112 GPa (the inverse of
/// alpha = sigma rho / a_H^2, tau = rho / a_H, a_H^3 = 3 F rho / (4 E')), slope from
/// Lambert-Fletcher, and the microhardness chosen so that the effective hardness ratio
/// h = c1 (4 sigma / (m 1 um))^c2 / E' is `h`.
inline scenes::SceneContact contact_at(double alpha, double tau, double c2, double h, double tolerance,
                                       const scenes::OutputSet& outputs) {
  scenes::SceneContact c;
  c.contact.rho_m = 0.01;
  c.contact.Eprime_Pa = 112e9;
  const double a_H = c.contact.rho_m / tau;
  c.loads_N = {4.0 * c.contact.Eprime_Pa * a_H * a_H * a_H / (3.0 * c.contact.rho_m)};
  c.contact.sigma_m = alpha * c.contact.rho_m / (tau * tau);
  c.contact.slope = lambert_fletcher_slope(c.contact.sigma_m);
  const double factor = std::pow(4.0 * c.contact.sigma_m / (c.contact.slope * 1e-6), c2);
  c.hardness = {h * c.contact.Eprime_Pa / factor, c2};
  c.tolerance = tolerance;
  c.outputs = outputs;
  c.name = "alpha " + std::to_string(alpha) + ", tau " + std::to_string(tau);
  return c;
}

/// `n` contacts, alpha log-uniform in [1e-3, 10], tau log-uniform in [30, 8000], c2 in
/// {0, -0.1, -0.23}, h log-uniform in [0.02, 0.09]: off the envelope's grid nodes on purpose.
inline scenes::Scene spread_scene(std::size_t n, double tolerance, std::uint64_t seed,
                                  const scenes::OutputSet& outputs) {
  scenes::Scene s;
  s.file = "(generated)";
  Lcg rng(seed);
  const double c2s[] = {0.0, -0.1, -0.23};
  for (std::size_t i = 0; i < n; ++i) {
    const double alpha = 1e-3 * std::pow(1e4, rng.next());
    const double tau = 30.0 * std::pow(8000.0 / 30.0, rng.next());
    const double c2 = c2s[std::size_t(rng.next() * 3) % 3];
    const double h = 0.02 * std::pow(0.09 / 0.02, rng.next());
    s.contacts.push_back(contact_at(alpha, tau, c2, h, tolerance, outputs));
  }
  return s;
}

}  // namespace roughsphere::test
