#include "roughsphere/datasets/csv_import.hpp"

#include <cstring>
#include <cerrno>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/input_file.hpp"
#include "roughsphere/model/input_limits.hpp"
#include "roughsphere/datasets/number_format.hpp"
#include "roughsphere/units/quote.hpp"

namespace roughsphere::datasets {
namespace {

struct QuantityInfo {
  Quantity quantity;
  const char* name;
  units::Dimension dimension;
  std::vector<double> PointTable::*field;
};
const std::array<QuantityInfo, 5> quantities{{
    {Quantity::load, "load", units::Dimension::force, &PointTable::load_N},
    {Quantity::contact_radius, "contact_radius", units::Dimension::length, &PointTable::contact_radius_m},
    {Quantity::compliance, "compliance", units::Dimension::length, &PointTable::compliance_m},
    {Quantity::contact_radius_uncertainty, "contact_radius_uncertainty", units::Dimension::length,
     &PointTable::contact_radius_uncertainty_m},
    {Quantity::compliance_uncertainty, "compliance_uncertainty", units::Dimension::length,
     &PointTable::compliance_uncertainty_m},
}};

const QuantityInfo& info(Quantity q) {
  for (const auto& i : quantities)
    if (i.quantity == q) return i;
  return quantities[0];
}

bool is_uncertainty(Quantity q) {
  return q == Quantity::contact_radius_uncertainty || q == Quantity::compliance_uncertainty;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

struct Line {
  std::size_t number;
  std::string text;
};

// The file's lines, numbered from 1, without line ends, skipping blank and '#' comment lines.
std::vector<Line> content_lines(const std::filesystem::path& path) {
  std::istringstream in(read_input_file(path));
  std::vector<Line> lines;
  std::string text;
  std::size_t number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    const std::string t = trim(text);
    if (t.empty() || t.front() == '#') continue;
    lines.push_back({number, text});
  }
  // The row and cell limits before any cell is parsed: a header and its data rows.
  const std::string file = path.string();
  limits::require_within(limits::Kind::rows, lines.size(),
                         "reading the " + std::to_string(lines.size()) + " rows of " + file);
  std::size_t cells = 0;
  for (const Line& l : lines) cells += 1 + static_cast<std::size_t>(std::count(l.text.begin(), l.text.end(), ','));
  limits::require_within(limits::Kind::cells, cells, "reading the " + std::to_string(cells) + " cells of " + file);
  return lines;
}

const char* si_unit(units::Dimension d) { return d == units::Dimension::force ? "N" : "m"; }

std::optional<double> parse_number(const std::string& cell) { return parse_scaled_decimal(cell, 1.0); }

// Checks and stores one cell's value (in the file's unit) into the table, converted to SI.
void store_value(PointTable& table, const ColumnLabel& column, const std::string& cell,
                 const std::string& file, std::size_t line) {
  if (cell.empty()) throw DataError(file, line, "empty cell in column '" + column.name + "'");
  const std::optional<double> v = parse_number(cell);
  if (!v)
    throw DataError(file, line, "cell " + units::quote_for_message(cell) + " in column '" + column.name + "' is not a number");
  if (!std::isfinite(*v))
    throw DataError(file, line, "cell " + units::quote_for_message(cell) + " in column '" + column.name + "' is not finite");
  const std::string value = column.name + " = " + (cell.size() > 60 ? units::quote_for_message(cell) : cell) + " " + column.unit;
  if (is_uncertainty(column.quantity)) {
    if (*v < 0.0) throw DataError(file, line, value + " must be >= 0");
  } else if (*v <= 0.0) {
    throw DataError(file, line, value + " must be > 0");
  }
  // The value must survive the conversion to SI: "1e306 kN" overflows to inf and "1e-320 nm"
  // underflows to 0 (or to a subnormal that has lost its digits).
  const double si = parse_scaled_decimal(cell, column.factor_to_SI).value_or(0.0);
  const bool representable = std::isfinite(si) && (si == 0.0 ? *v == 0.0 : std::isnormal(si));
  if (!representable)
    throw DataError(file, line, value + " is out of range once converted to SI (" +
                                    shortest_repr(si) + " " + si_unit(info(column.quantity).dimension) +
                                    ")");
  std::vector<double>& values = table.*(info(column.quantity).field);
  values.push_back(si);
}

void require_quantities(const std::vector<ColumnLabel>& columns, const std::string& file,
                        std::size_t line, const std::string& what) {
  auto has = [&](Quantity q) {
    for (const auto& c : columns)
      if (c.quantity == q) return true;
    return false;
  };
  if (!has(Quantity::load)) throw DataError(file, line, what + " has no 'load' column");
  if (!has(Quantity::contact_radius) && !has(Quantity::compliance))
    throw DataError(file, line, what + " has neither a 'contact_radius' nor a 'compliance' column");
  if (has(Quantity::contact_radius_uncertainty) && !has(Quantity::contact_radius))
    throw DataError(file, line, what + " has 'contact_radius_uncertainty' without 'contact_radius'");
  if (has(Quantity::compliance_uncertainty) && !has(Quantity::compliance))
    throw DataError(file, line, what + " has 'compliance_uncertainty' without 'compliance'");
}

}  // namespace

std::string accepted_column_names() {
  std::string s;
  for (const auto& q : quantities) s += (s.empty() ? "" : ", ") + std::string(q.name);
  return s;
}

ColumnLabel parse_column_label(const std::string& text, const std::string& file, std::size_t line) {
  const std::string t = trim(text);
  const auto open = t.find('[');
  const auto close = t.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open ||
      close != t.size() - 1)
    throw DataError(file, line, "column '" + t + "' has no unit in brackets (write e.g. 'load [N]', "
                                "'contact_radius [mm]')");
  ColumnLabel label{};
  label.name = trim(t.substr(0, open));
  label.unit = trim(t.substr(open + 1, close - open - 1));
  const QuantityInfo* found = nullptr;
  for (const auto& q : quantities)
    if (label.name == q.name) found = &q;
  if (!found)
    throw DataError(file, line, "unknown column '" + label.name + "' (accepted: " +
                                    accepted_column_names() + ")");
  label.quantity = found->quantity;
  if (label.unit.empty())
    throw DataError(file, line, "column '" + label.name + "' has an empty unit; accepted: " +
                                    units::accepted_units(found->dimension));
  try {
    label.factor_to_SI = units::unit_factor(label.unit, found->dimension);
  } catch (const units::UnitError& e) {
    throw DataError(file, line, "column '" + label.name + "': " + e.what());
  }
  return label;
}

PointTable read_points_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::vector<Line> lines = content_lines(path);
  if (lines.empty()) throw DataError(file, 0, "no header line (expected e.g. 'load [N], contact_radius [mm]')");

  const Line& header = lines.front();
  // A semicolon- or tab-separated file (a spreadsheet's export in many locales) would otherwise
  // be read as one column whose unit is the rest of the line.
  if (header.text.find(',') == std::string::npos) {
    const char* found = header.text.find(';') != std::string::npos    ? "semicolons"
                        : header.text.find('\t') != std::string::npos ? "tabs"
                                                                      : nullptr;
    if (found)
      throw DataError(file, header.number, std::string("the header is separated by ") + found +
                                               ": the delimiter must be a comma (e.g. 'load [N], "
                                               "contact_radius [mm]')");
  }
  std::vector<ColumnLabel> columns;
  for (const std::string& cell : split_cells(header.text)) {
    ColumnLabel c = parse_column_label(cell, file, header.number);
    for (const auto& seen : columns)
      if (seen.quantity == c.quantity)
        throw DataError(file, header.number, "duplicate column '" + c.name + "'");
    columns.push_back(std::move(c));
  }
  require_quantities(columns, file, header.number, "the header");

  PointTable table;
  for (const ColumnLabel& c : columns)
    table.units_as_written += (table.units_as_written.empty() ? "" : ", ") + c.name + " [" + c.unit + "]";
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = split_cells(lines[i].text);
    if (cells.size() != columns.size())
      throw DataError(file, lines[i].number, std::to_string(cells.size()) + " cells, but the header (line " +
                                                 std::to_string(header.number) + ") has " +
                                                 std::to_string(columns.size()) + " columns");
    for (std::size_t c = 0; c < columns.size(); ++c)
      store_value(table, columns[c], cells[c], file, lines[i].number);
  }
  if (table.load_N.empty()) throw DataError(file, 0, "no data rows after the header");
  return table;
}

namespace {

// The two axes of a WebPlotDigitizer export, from the metadata's labels: load and one measurement.
std::vector<ColumnLabel> parse_axes(const std::string& x, const std::string& y,
                                    const std::string& label_file, std::size_t label_line) {
  const std::vector<ColumnLabel> axes{parse_column_label(x, label_file, label_line),
                                      parse_column_label(y, label_file, label_line)};
  if (axes[0].quantity == axes[1].quantity)
    throw DataError(label_file, label_line, "both axes are '" + axes[0].name + "'");
  require_quantities(axes, label_file, label_line, "the axes (x, y)");
  return axes;
}

std::string axes_as_written(const std::vector<ColumnLabel>& axes) {
  return "x = " + axes[0].name + " [" + axes[0].unit + "], y = " + axes[1].name + " [" + axes[1].unit + "]";
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Row 1 of a wide export: a name over each X, nothing over each Y.
bool is_name_row(const std::vector<std::string>& cells) {
  if (cells.size() < 2 || cells.size() % 2 != 0) return false;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if ((i % 2 == 0) == cells[i].empty()) return false;
  return true;
}

// Row 2: X,Y,X,Y,... (as many pairs as names).
bool is_axis_row(const std::vector<std::string>& cells, std::size_t count) {
  if (cells.size() != count) return false;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (lower(cells[i]) != (i % 2 == 0 ? "x" : "y")) return false;
  return true;
}

}  // namespace

bool is_webplotdigitizer_wide(const std::filesystem::path& path) {
  const std::vector<Line> lines = content_lines(path);
  if (lines.size() < 2) return false;
  const std::vector<std::string> names = split_cells(lines[0].text);
  return is_name_row(names) && is_axis_row(split_cells(lines[1].text), names.size());
}

std::vector<NamedPointTable> read_webplotdigitizer_wide_csv(const std::filesystem::path& path,
                                                            const std::string& x, const std::string& y,
                                                            const std::string& label_file,
                                                            std::size_t label_line) {
  const std::string file = path.string();
  const std::vector<ColumnLabel> axes = parse_axes(x, y, label_file, label_line);

  const std::vector<Line> lines = content_lines(path);
  if (lines.size() < 2 || !is_name_row(split_cells(lines[0].text)))
    throw DataError(file, lines.empty() ? 0 : lines[0].number,
                    "not a WebPlotDigitizer wide export (row 1: a name over each X column, e.g. 'Red,,Green,')");
  const std::vector<std::string> header = split_cells(lines[0].text);
  if (!is_axis_row(split_cells(lines[1].text), header.size()))
    throw DataError(file, lines[1].number, "expected the axis row X,Y,X,Y,... under the dataset names");
  std::vector<NamedPointTable> sets;
  for (std::size_t i = 0; i < header.size(); i += 2) {
    for (const auto& seen : sets)
      if (seen.name == header[i])
        throw DataError(file, lines[0].number, "dataset name '" + header[i] + "' appears twice");
    NamedPointTable t;
    t.name = header[i];
    t.points.units_as_written = axes_as_written(axes);
    sets.push_back(std::move(t));
  }
  std::vector<bool> ended(sets.size(), false);
  for (std::size_t l = 2; l < lines.size(); ++l) {
    const std::vector<std::string> cells = split_cells(lines[l].text);
    if (cells.size() > header.size())
      throw DataError(file, lines[l].number, std::to_string(cells.size()) + " cells, but the header (line " +
                                                 std::to_string(lines[0].number) + ") names " +
                                                 std::to_string(sets.size()) + " dataset(s), " +
                                                 std::to_string(header.size()) + " columns");
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const std::string cx = 2 * k < cells.size() ? cells[2 * k] : std::string();
      const std::string cy = 2 * k + 1 < cells.size() ? cells[2 * k + 1] : std::string();
      if (cx.empty() && cy.empty()) {
        ended[k] = true;  // a shorter dataset's trailing empty cells
        continue;
      }
      const std::string who = "dataset '" + sets[k].name + "'";
      if (cx.empty() || cy.empty())
        throw DataError(file, lines[l].number, who + (cx.empty() ? " has a y value ('" + cy + "') but an empty x cell"
                                                                  : " has an x value ('" + cx + "') but an empty y cell"));
      if (ended[k])
        throw DataError(file, lines[l].number, who + " continues after an empty row: a dataset's "
                                                   "points must be contiguous");
      store_value(sets[k].points, axes[0], cx, file, lines[l].number);
      store_value(sets[k].points, axes[1], cy, file, lines[l].number);
    }
  }
  for (const auto& t : sets)
    if (t.points.load_N.empty()) throw DataError(file, 0, "dataset '" + t.name + "' has no points");
  return sets;
}

PointTable read_webplotdigitizer_csv(const std::filesystem::path& path, const std::string& x,
                                     const std::string& y, const std::string& label_file,
                                     std::size_t label_line) {
  const std::string file = path.string();
  const std::vector<ColumnLabel> axes = parse_axes(x, y, label_file, label_line);

  const std::vector<Line> lines = content_lines(path);
  PointTable table;
  table.units_as_written = axes_as_written(axes);
  bool in_data = false;
  for (const Line& l : lines) {
    const std::vector<std::string> cells = split_cells(l.text);
    bool any_number = false;
    for (const auto& c : cells) any_number = any_number || parse_number(c).has_value();
    if (!in_data && !any_number) continue;  // WebPlotDigitizer's optional header lines
    in_data = true;
    if (cells.size() != 2)
      throw DataError(file, l.number, std::to_string(cells.size()) +
                                          " cells; a WebPlotDigitizer export has 2 (x, y) per line");
    store_value(table, axes[0], cells[0], file, l.number);
    store_value(table, axes[1], cells[1], file, l.number);
  }
  if (table.load_N.empty()) throw DataError(file, 0, "no x,y points");
  return table;
}

}  // namespace roughsphere::datasets
