#include "fit_points_source.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "fit_points_csv.hpp"
#include "option_error.hpp"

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

}  // namespace

fitting::FitTable load_fit_points(const std::string& path, const std::vector<std::string>& sets) {
  if (!ends_with(path, ".csv"))
    throw OptionError("--data", "'" + path + "': unknown format (this build reads .csv tables)");
  std::ifstream in(path);
  if (!in) throw OptionError("--data", "cannot open '" + path + "' for reading");
  return select_sets(read_fit_points_csv(in, path), sets);
}

}  // namespace roughsphere::cli
