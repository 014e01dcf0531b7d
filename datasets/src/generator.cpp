#include "roughsphere/datasets/generator.hpp"

#include <cmath>
#include <cstdio>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/datasets/portable_random.hpp"

namespace roughsphere::datasets {
namespace {

std::string hex(std::uint64_t x) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(x));
  return buf;
}

std::string percent(double s) { return shortest_repr(100.0 * s) + " %"; }

// A reading: truth (1 + s z). With s <= 0.05 and |z| < 12.2 the factor stays above 0.39.
double read_with_scatter(double truth, double rel_sd, PortableNormal& normal) {
  return truth * (1.0 + rel_sd * normal());
}

/// One truncated deviate (|z| <= 3, by redrawing).
double truncated_normal(PortableNormal& normal) {
  for (;;) {
    const double z = normal();
    if (z >= -3.0 && z <= 3.0) return z;
  }
}

/// Draws the specimen's true sigma, m and c1 (InputDraws); returns the notes' sentence.
std::string draw_inputs(const InputDraws& d, DataSet& truth, std::uint64_t seed) {
  // Its own stream, so the readings' scatter is the same with or without draws.
  PortableNormal normal(splitmix64(seed ^ 0x696e707574735eedULL));
  std::string drawn;
  auto draw = [&](const char* name, double& value, double s, const char* unit, double scale) {
    if (s == 0.0) return;
    value *= 1.0 + s * truncated_normal(normal);
    drawn += std::string(drawn.empty() ? "" : ", ") + name + " " + shortest_repr(value * scale) + unit;
  };
  draw("sigma", truth.sigma_m, d.sigma_rel_sd, " um", 1e6);
  draw("m", truth.slope, d.slope_rel_sd, "", 1.0);
  if (truth.c1_Pa) draw("c1", *truth.c1_Pa, d.c1_rel_sd, " GPa", 1e-9);
  return "Inputs drawn per set: the truth model saw x = nominal x (1 + s z), z ~ N(0,1) truncated to "
         "|z| <= 3 (Marsaglia polar, its own stream from the set seed), with s = " +
         percent(d.sigma_rel_sd) + " for sigma, " + percent(d.slope_rel_sd) + " for m, " +
         percent(d.c1_rel_sd) + " for c1; drawn: " + drawn +
         ". The attributes state the nominal values; [uncertainty] states s.";
}

}  // namespace

std::uint64_t set_seed(std::uint64_t master_seed, const std::string& set_name) {
  return splitmix64(master_seed ^ fnv1a64(set_name));
}

DataSet generate_set(const SyntheticFamily& family, const TruthModel& truth,
                     const std::string& truth_label, std::uint64_t master_seed,
                     const std::string& program_version) {
  const std::string& name = family.specimen.name;
  const ScatterModel& sc = family.scatter;
  for (const double s : {sc.contact_radius_rel_sd, sc.compliance_rel_sd})
    if (!(s > 0.0 && s <= 0.05))
      throw DataError("", 0, "family '" + name + "': relative scatter " + shortest_repr(s) +
                                 " must be in 0 < s <= 0.05");
  if (family.load_N.empty()) throw DataError("", 0, "family '" + name + "' has no loads");
  if (const auto& d = family.drawn_inputs)
    for (const double s : {d->sigma_rel_sd, d->slope_rel_sd, d->c1_rel_sd})
      if (!(s >= 0.0 && s <= 0.2))
        throw DataError("", 0, "family '" + name + "': relative input uncertainty " + shortest_repr(s) +
                                   " must be in 0 <= s <= 0.2");

  const std::uint64_t seed = set_seed(master_seed, name);
  PortableNormal normal(seed);
  DataSet s = family.specimen;
  s.synthetic = true;
  s.source = std::string(generator_name) + " v" + std::to_string(generator_version) +
             " (roughsphere " + program_version + ", `roughsphere datasets generate`); truth model: " +
             truth_label + "; master seed " + std::to_string(master_seed) + ", set seed " + hex(seed) +
             ". Synthetic: not a measurement.";
  std::string scatter = "Scatter model: each reading = truth x (1 + s z), z ~ N(0,1) (Marsaglia polar "
                        "method on std::mt19937_64 seeded with the set seed; per load, radius drawn "
                        "before compliance), s = " + percent(sc.contact_radius_rel_sd) +
                        " for the contact radius";
  if (family.measure_compliance) scatter += ", " + percent(sc.compliance_rel_sd) + " for the compliance";
  scatter += "; loads nominal; uncertainty = s x reading.";
  s.notes = s.notes.empty() ? scatter : s.notes + " " + scatter;
  // Without draws the generator scatters only the readings: every input it was given, and the
  // loads, are exact (u_input = 0, stated, not unknown). With draws, sigma, m and c1 carry theirs.
  s.input_uncertainty.emplace();
  for (const char* key : {"sigma", "m", "rho", "E1", "nu1", "E2", "nu2", "load"})
    (*s.input_uncertainty)[key] = units::UncertaintyText{};
  if (s.c1_Pa) (*s.input_uncertainty)["c1"] = units::UncertaintyText{};
  if (s.c2) (*s.input_uncertainty)["c2"] = units::UncertaintyText{};
  if (s.H_mic_Pa) (*s.input_uncertainty)["H_mic"] = units::UncertaintyText{};
  if (s.mu) (*s.input_uncertainty)["mu"] = units::UncertaintyText{};
  DataSet truth_specimen = s;  // what the truth sees: attributes only, with the drawn inputs
  if (const auto& d = family.drawn_inputs) {
    s.notes += " " + draw_inputs(*d, truth_specimen, seed);
    (*s.input_uncertainty)["sigma"] = units::UncertaintyText{d->sigma_rel_sd, d->sigma_rel_sd > 0.0};
    (*s.input_uncertainty)["m"] = units::UncertaintyText{d->slope_rel_sd, d->slope_rel_sd > 0.0};
    if (s.c1_Pa) (*s.input_uncertainty)["c1"] = units::UncertaintyText{d->c1_rel_sd, d->c1_rel_sd > 0.0};
  }

  s.load_N = family.load_N;
  s.contact_radius_m.clear();
  s.compliance_m.clear();
  s.contact_radius_uncertainty_m.clear();
  s.compliance_uncertainty_m.clear();
  DataSet specimen = truth_specimen;
  specimen.load_N.clear();
  for (const double F : family.load_N) {
    const TruthPoint t = truth(specimen, F);
    if (!t.usable || !(t.contact_radius_m > 0.0) || !(t.compliance_m > 0.0))
      throw DataError("", 0, "family '" + name + "': truth model " + truth_label + " gave no usable " +
                                 "result at load " + shortest_repr(F) + " N" +
                                 (t.message.empty() ? "" : ": " + t.message));
    const double a = read_with_scatter(t.contact_radius_m, sc.contact_radius_rel_sd, normal);
    s.contact_radius_m.push_back(a);
    s.contact_radius_uncertainty_m.push_back(sc.contact_radius_rel_sd * a);
    if (family.measure_compliance) {
      const double k = read_with_scatter(t.compliance_m, sc.compliance_rel_sd, normal);
      s.compliance_m.push_back(k);
      s.compliance_uncertainty_m.push_back(sc.compliance_rel_sd * k);
    }
  }
  validate(s, "generated set");
  return s;
}

std::map<std::string, std::vector<DataSet>> generate_synthetic_sets(
    const std::vector<SyntheticFamily>& families, const GeneratorOptions& options) {
  std::map<std::string, std::vector<DataSet>> files;
  for (const SyntheticFamily& f : families) {
    const std::string truth_name = options.truth_override.value_or(f.truth);
    const auto it = options.truths.find(truth_name);
    if (it == options.truths.end()) {
      std::string available;
      for (const auto& [n, model] : options.truths) available += (available.empty() ? "" : ", ") + n;
      throw DataError("", 0, "family '" + f.specimen.name + "' needs truth model '" + truth_name +
                                 "', which this build does not provide (available: " +
                                 (available.empty() ? "none" : available) + ")");
    }
    files["synthetic-" + truth_name + f.file_suffix + ".h5"].push_back(
        generate_set(f, it->second, truth_name, options.master_seed, options.program_version));
  }
  return files;
}

}  // namespace roughsphere::datasets
