#include "fit_points_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <vector>

#include "option_error.hpp"
#include "roughsphere/model/input_limits.hpp"

namespace roughsphere::cli {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(trim(field));
      field.clear();
    } else {
      field += ch;
    }
  }
  out.push_back(trim(field));
  return out;
}

using Member = std::optional<double> fitting::FitPoint::*;
const std::map<std::string, Member>& numeric_columns() {
  static const std::map<std::string, Member> columns = {
      {"alpha", &fitting::FitPoint::alpha},
      {"tau", &fitting::FitPoint::tau},
      {"P0_ratio", &fitting::FitPoint::P0_ratio},
      {"a_L_ratio", &fitting::FitPoint::a_L_ratio},
      {"omega_b_edge_ratio", &fitting::FitPoint::omega_b_edge_ratio},
      {"kappa_ratio", &fitting::FitPoint::kappa_ratio},
      {"rel_uncertainty", &fitting::FitPoint::rel_uncertainty}};
  return columns;
}

}  // namespace

fitting::FitTable read_fit_points_csv(std::istream& in, const std::string& name,
                                      const std::string& option) {
  fitting::FitTable table;
  table.source = name;
  std::vector<std::string> header;
  std::string line;
  int line_no = 0;
  auto where = [&](const std::string& column) {
    return name + " line " + std::to_string(line_no) + (column.empty() ? "" : ", column " + column);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> fields = split(t);
    if (header.empty()) {
      header = fields;
      bool any_quantity = false;
      for (size_t i = 0; i < header.size(); ++i) {
        const std::string& h = header[i];
        if (h != "set" && !numeric_columns().count(h))
          throw OptionError(option, where("") + ": unknown column '" + h +
                                        "' (known: set, alpha, tau, P0_ratio, a_L_ratio, "
                                        "omega_b_edge_ratio, kappa_ratio, rel_uncertainty)");
        for (size_t j = 0; j < i; ++j)
          if (header[j] == h) throw OptionError(option, where("") + ": column '" + h + "' twice");
        any_quantity = any_quantity || (h != "set" && h != "alpha" && h != "tau" &&
                                        h != "rel_uncertainty");
      }
      if (!any_quantity)
        throw OptionError(option, where("") +
                                      ": the header has no observed quantity (P0_ratio, a_L_ratio, "
                                      "omega_b_edge_ratio or kappa_ratio)");
      continue;
    }
    if (fields.size() != header.size())
      throw OptionError(option, where("") + ": " + std::to_string(fields.size()) +
                                    " fields, the header has " + std::to_string(header.size()));
    fitting::FitPoint p;
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& cell = fields[i];
      if (header[i] == "set") {
        p.set = cell;
        continue;
      }
      if (cell.empty()) continue;  // not known
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size() || errno == ERANGE)
        throw OptionError(option, where(header[i]) + ": '" + cell + "' is not a number");
      if (!std::isfinite(v))
        throw OptionError(option, where(header[i]) + ": " + header[i] + " = " + cell +
                                      " is not finite (leave the cell empty when not known)");
      p.*(numeric_columns().at(header[i])) = v;
    }
    table.points.push_back(p);
    if (table.points.size() > limits::value(limits::Kind::rows)) {
      // Over the row limit: count the rest (cheap) for the estimate, then refuse.
      std::size_t rows = table.points.size();
      while (std::getline(in, line)) rows += !trim(line).empty() && trim(line)[0] != '#';
      limits::require_within(limits::Kind::rows, rows, "reading the " + std::to_string(rows) + " rows of " + name);
    }
  }
  if (header.empty()) throw OptionError(option, name + ": no header line (the file is empty)");
  return table;
}

}  // namespace roughsphere::cli
