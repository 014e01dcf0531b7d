#include "fit_points_source.hpp"

#include <cmath>
#include <cstring>
#include <cerrno>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "fit_points_csv.hpp"
#include "input_text.hpp"
#include "option_error.hpp"
#include "roughsphere/datasets/csv_import.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/metadata.hpp"
#include "roughsphere/datasets/store.hpp"
#include "roughsphere/datasets/sweep_table.hpp"
#include "roughsphere/validation/set_contact.hpp"

namespace roughsphere::cli {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

fitting::FitTable select_sets(fitting::FitTable table, const std::vector<std::string>& sets) {
  if (sets.empty()) return table;
  std::set<std::string> present;
  for (const auto& p : table.points) present.insert(p.set);
  for (const std::string& s : sets) {
    if (!present.count(s)) {
      std::string known;
      for (const std::string& k : present)
        if (!k.empty()) known += (known.empty() ? "" : ", ") + k;
      throw OptionError("--set", "'" + s + "' is not a set of " + table.source +
                                     (known.empty() ? " (it has no 'set' column)"
                                                    : " (its sets: " + known + ")"));
    }
  }
  auto& pts = table.points;
  pts.erase(std::remove_if(pts.begin(), pts.end(),
                           [&](const fitting::FitPoint& p) {
                             return std::find(sets.begin(), sets.end(), p.set) == sets.end();
                           }),
            pts.end());
  table.sets = sets;
  return table;
}

/// The full-model sweep: every converged row with 0.01 <= P0' (the range the paper fitted on)
/// gives P0', a_L', w_b'(1) and kappa'. Each (c2, c1/E') slice is a "set", named like
/// "c2=-0.23,c1/E'=0.05598".
fitting::FitTable points_from_sweep(const datasets::SweepTable& t, const std::string& path) {
  fitting::FitTable table;
  table.source = path + " (full-model sweep, converged rows with P0' >= 0.01)";
  const auto& alpha = t.column("alpha").values;
  const auto& tau = t.column("tau").values;
  const auto& c2 = t.column("c2").values;
  const auto& c1 = t.column("c1_over_Eprime").values;
  const auto& P0 = t.column("P0_ratio").values;
  const auto& aL = t.column("a_L_ratio").values;
  const auto& edge = t.column("omega_b_edge_ratio").values;
  const auto& kappa = t.column("kappa_ratio").values;
  const auto& sigma = t.column("sigma").values;
  const auto& slope = t.column("slope").values;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (t.status[i] != "converged" || !(P0[i] >= 0.01)) continue;
    fitting::FitPoint p;
    p.alpha = alpha[i];
    p.tau = tau[i];
    p.P0_ratio = P0[i];
    p.a_L_ratio = aL[i];
    p.omega_b_edge_ratio = edge[i];
    p.kappa_ratio = kappa[i];
    p.c2 = c2[i];
    // h = c1 (4 sigma / (m 1 um))^c2 / E' (extended_h); c1 / E' is the sweep's axis.
    p.h = c1[i] * std::pow(4.0 * sigma[i] / (slope[i] * 1e-6), c2[i]);
    p.set = fmt::format("c2={:.4g},c1/E'={:.4g}", c2[i], c1[i]);
    table.points.push_back(p);
  }
  return table;
}

/// Measurement sets: a_L' = a_L / a_H and kappa' = kappa / kappa_H at each load, with the relative
/// uncertainty of the radius reading (or of the compliance where only it is given).
fitting::FitTable points_from_data_file(const datasets::DataFile& f) {
  fitting::FitTable table;
  table.source = f.path;
  for (const datasets::DataSet& set : f.sets)
    for (const validation::NormalisedPoint& n : validation::normalised_points(set)) {
      fitting::FitPoint p;
      p.alpha = n.alpha;
      p.tau = n.tau;
      p.set = set.name;
      p.a_L_ratio = n.a_L_ratio;
      p.kappa_ratio = n.kappa_ratio;
      p.a_L_rel_uncertainty = n.a_L_rel_uncertainty;
      p.kappa_rel_uncertainty = n.kappa_rel_uncertainty;
      table.points.push_back(p);
    }
  return table;
}

fitting::FitTable load_hdf5(const std::string& path) {
  try {
    return points_from_sweep(datasets::read_sweep_table(path), path);
  } catch (const datasets::DataError&) {
    // Not a sweep: read it as a data-set file (its error is the one worth reporting).
  }
  try {
    return points_from_data_file(datasets::read_data_file(path));
  } catch (const datasets::DataError& e) {
    throw OptionError("--data", std::string(e.what()) + " (expected a data-set file or a full-model sweep)");
  }
}

/// Per quantity, over the selected points: a fit takes a quantity's uncertainties from every point
/// observing it or from none. A quantity whose uncertainty only some selected points give (or a
/// zero uncertainty, which cannot weight) is fitted unweighted, and a note says so.
std::vector<std::string> settle_weights(fitting::FitTable& table) {
  std::vector<std::string> notes;
  struct Field {
    const char* quantity;
    const char* reading;
    std::optional<double> fitting::FitPoint::*observed;
    std::optional<double> fitting::FitPoint::*uncertainty;
  };
  const Field fields[] = {
      {"a_L_ratio", "contact_radius_uncertainty", &fitting::FitPoint::a_L_ratio,
       &fitting::FitPoint::a_L_rel_uncertainty},
      {"kappa_ratio", "compliance_uncertainty", &fitting::FitPoint::kappa_ratio,
       &fitting::FitPoint::kappa_rel_uncertainty}};
  for (const Field& f : fields) {
    std::size_t observed = 0, usable = 0;
    for (const fitting::FitPoint& p : table.points) {
      if (!(p.*f.observed)) continue;
      ++observed;
      if ((p.*f.uncertainty) && *(p.*f.uncertainty) > 0.0) ++usable;
    }
    if (usable == observed) continue;
    if (usable > 0)
      notes.push_back(fmt::format("{}: {} of the {} selected points give a {} (> 0); {} is fitted "
                                  "unweighted (give it for every point, or for none)",
                                  f.quantity, usable, observed, f.reading, f.quantity));
    for (fitting::FitPoint& p : table.points) (p.*f.uncertainty).reset();
  }
  return notes;
}

// A table header with units in brackets ("load [N], contact_radius [mm]"), or a WebPlotDigitizer
// export (numbers in two columns, or its wide header): the fit table's own header has neither.
bool looks_like_import_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    if (line.find('[') != std::string::npos) return true;
    return datasets::is_webplotdigitizer_wide(path) ||
           (line.find_first_of("0123456789") == b && std::count(line.begin(), line.end(), ',') == 1);
  }
  return false;
}

}  // namespace

fitting::FitTable load_fit_points(const std::string& path, const std::vector<std::string>& sets,
                                  const std::optional<std::string>& meta) {
  auto weighted = [](fitting::FitTable table) {
    for (const std::string& note : settle_weights(table)) std::cerr << "roughsphere fit: note: " << note << '\n';
    return table;
  };
  if (meta) {
    // The import CSV: the same reader as `datasets import`, then as a data-set file.
    datasets::DataFile f;
    f.path = path;
    try {
      f.sets = datasets::import_data_sets(path, datasets::read_metadata_toml(*meta));
    } catch (const datasets::DataError& e) {
      throw OptionError("--data", e.what());
    }
    return weighted(select_sets(points_from_data_file(f), sets));
  }
  if (ends_with(path, ".h5")) {
    return weighted(select_sets(load_hdf5(path), sets));
  }
  if (!ends_with(path, ".csv"))
    throw OptionError("--data", "'" + path + "': unknown format (expected .csv or .h5)");
  std::istringstream in(read_text("--data", path));
  if (looks_like_import_csv(path))
    throw OptionError("--meta", "'" + path + "' is a `datasets import` CSV (its header names units, "
                                "e.g. 'load [N]'): give its metadata with --meta FILE.toml");
  return select_sets(read_fit_points_csv(in, path), sets);
}

}  // namespace roughsphere::cli
