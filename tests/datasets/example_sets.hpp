#pragma once
// Small, hand-made data sets for the store's tests. The numbers are arbitrary but physical in
// magnitude (steel-like moduli, mm radii, um roughness); they are not measurements.
#include "roughsphere/datasets/dataset.hpp"

namespace roughsphere::test {

inline datasets::DataSet example_set(const std::string& name = "example-a") {
  datasets::DataSet s;
  s.name = name;
  s.title = "Test set " + name;
  s.source = "hand-made test fixture (tests/datasets/example_sets.hpp)";
  s.synthetic = true;
  s.materials = "steel sphere / steel plate";
  s.E1_Pa = 207e9;
  s.nu1 = 0.3;
  s.E2_Pa = 207e9;
  s.nu2 = 0.3;
  s.rho_m = 12.7e-3;
  s.sigma_m = 1.2e-6;
  s.slope = 0.083;
  s.c1_Pa = 6.27e9;
  s.c2 = -0.23;
  s.digitized = "none";
  s.notes = "a note with UTF-8: \xC2\xB5m";
  s.load_N = {1.0, 10.0, 100.0 / 3.0};
  s.contact_radius_m = {0.10e-3, 0.21e-3, 0.1 / 3.0 * 1e-2};
  s.contact_radius_uncertainty_m = {0.005e-3, 0.0, 1e-5};
  return s;
}

}  // namespace roughsphere::test
