#pragma once
// The generator of synthetic measurement-style data sets: a "truth" model stands for nature, a
// seeded scatter model stands for the measurement. The truth is pluggable (the CLI binds the
// compact, full or Greenwood-Tripp model), so this library stays free of the model.
//
// Scatter model (documented in datasets/README.md, "Synthetic sets"): every reading is the truth
// times (1 + s z), z ~ N(0, 1) independent per reading (PortableNormal), with a relative standard
// deviation s per quantity (a few percent, at most 5 %, so that a reading is always positive:
// |z| < 12.2 for the polar method on 53-bit uniforms). Loads are nominal (no error). The stored
// per-point uncertainty is s times the reading. Each set's stream is seeded from the master seed
// and the set's name, so adding or removing a family does not change the other sets.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "roughsphere/datasets/dataset.hpp"

namespace roughsphere::datasets {

/// Name and version of the scatter/seeding scheme; bump the version when its output changes.
inline constexpr const char* generator_name = "roughsphere synthetic-measurements";
inline constexpr int generator_version = 1;
/// The master seed used for the shipped files unless told otherwise.
inline constexpr std::uint64_t default_master_seed = 20050701;

/// What the truth model returns for one load.
struct TruthPoint {
  double contact_radius_m = 0.0;  ///< a_L (m)
  double compliance_m = 0.0;      ///< kappa (m)
  bool usable = false;            ///< false: not converged or outside validity; see message
  std::string message;
};

/// The model that stands for nature: takes the specimen (a DataSet's attributes; its point arrays
/// are empty) and one load (N).
using TruthModel = std::function<TruthPoint(const DataSet& specimen, double load_N)>;

struct ScatterModel {
  double contact_radius_rel_sd = 0.03;  ///< relative standard deviation of a radius reading
  double compliance_rel_sd = 0.04;      ///< relative standard deviation of a compliance reading
};

/// Inputs drawn per set (issue 14): the specimen the truth model sees has
/// x = x_nominal (1 + s z), z ~ N(0, 1) truncated to |z| <= 3 by redrawing (its own stream, seeded
/// from the set seed), while the set states the nominal x and, in its [uncertainty] table, the
/// relative standard uncertainty s (the truncation makes the true spread 0.987 s: s is slightly
/// conservative). s = 0: the input is exact. 0 <= s <= 0.2.
struct InputDraws {
  double sigma_rel_sd = 0.0;  ///< RMS roughness sigma
  double slope_rel_sd = 0.0;  ///< asperity slope m
  double c1_rel_sd = 0.0;     ///< microhardness coefficient c1
};

/// One synthetic data set to generate.
struct SyntheticFamily {
  DataSet specimen;  ///< name, title, materials, E, nu, rho, sigma, m, c1/c2 or H_mic, mu, notes
  std::string truth;  ///< name of the truth model it is meant for: "full", "greenwood-tripp", ...
  std::vector<double> load_N;
  bool measure_compliance = false;  ///< compliance as well as contact radius
  ScatterModel scatter;
  /// Inputs drawn per set (nullopt: the truth sees the stated inputs, all exact).
  std::optional<InputDraws> drawn_inputs;
  /// Appended to the output file's name: "synthetic-<truth><suffix>.h5".
  std::string file_suffix;
};

/// The seed of one set's stream: splitmix64(master ^ fnv1a64(name)).
std::uint64_t set_seed(std::uint64_t master_seed, const std::string& set_name);

/// Generates one set: the family's specimen with synthetic = true, a source naming the generator,
/// the program version, the truth model, the master and set seeds, and notes describing the
/// scatter. Throws DataError when the truth is not usable at some load (no set is ever made from
/// a failed solve) or the scatter is outside 0 < s <= 0.05.
DataSet generate_set(const SyntheticFamily& family, const TruthModel& truth,
                     const std::string& truth_label, std::uint64_t master_seed,
                     const std::string& program_version);

struct GeneratorOptions {
  std::uint64_t master_seed = default_master_seed;
  std::string program_version;                ///< e.g. the project version "0.1.0"
  std::map<std::string, TruthModel> truths;   ///< available truth models by name
  /// Use this truth model for every family (e.g. "compact" for a test run before the full model
  /// exists). The output files are then named after it, so they cannot pass for the shipped ones.
  std::optional<std::string> truth_override;
};

/// Generates every family; returns the sets grouped by output file name, which is
/// "synthetic-<truth><file_suffix>.h5" (one file per source: per truth model and input scheme). Throws DataError naming the
/// family when its truth model is not among `options.truths`.
std::map<std::string, std::vector<DataSet>> generate_synthetic_sets(
    const std::vector<SyntheticFamily>& families, const GeneratorOptions& options);

/// The families of the shipped synthetic sets, in the style of the TA, GJM and KYH experiments
/// (smooth steel spheres on rough steel and copper plates; see synthetic_families.cpp).
const std::vector<SyntheticFamily>& shipped_families();

}  // namespace roughsphere::datasets
