#include "roughsphere/batch/batch_inputs.hpp"

#include <stdexcept>

#include "roughsphere/datasets/number_format.hpp"

namespace roughsphere::batch {

namespace {

using units::Dimension;

struct InputInfo {
  std::string_view name;
  Dimension dimension;
};

// In the order of enum Input.
constexpr std::array<InputInfo, input_count> inputs{{
    {"rho", Dimension::length},          {"rho1", Dimension::length},
    {"rho2", Dimension::length},         {"Eprime", Dimension::pressure},
    {"E1", Dimension::pressure},         {"nu1", Dimension::dimensionless},
    {"E2", Dimension::pressure},         {"nu2", Dimension::dimensionless},
    {"sigma", Dimension::length},        {"m", Dimension::dimensionless},
    {"F", Dimension::force},             {"c1", Dimension::pressure},
    {"c2", Dimension::dimensionless},    {"Hmic", Dimension::pressure},
    {"mu", Dimension::dimensionless},    {"eta", Dimension::per_area},
    {"beta", Dimension::length},         {"tolerance", Dimension::dimensionless},
}};

std::string known_columns() {
  std::string s = "model";
  for (const InputInfo& i : inputs) s += ", " + std::string(i.name);
  return s;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view input_name(Input input) { return inputs[static_cast<std::size_t>(input)].name; }
Dimension input_dimension(Input input) { return inputs[static_cast<std::size_t>(input)].dimension; }

std::optional<Input> input_called(std::string_view name) {
  for (std::size_t i = 0; i < input_count; ++i)
    if (inputs[i].name == name) return static_cast<Input>(i);
  return std::nullopt;
}

void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  for (;;) {
    const auto comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return;
    line.remove_prefix(comma + 1);
  }
}

std::vector<Column> parse_header(std::string_view header_line, const RowInputs& fixed) {
  std::vector<std::string_view> cells;
  split_cells(header_line, cells);
  std::vector<Column> columns;
  for (std::string_view cell : cells) {
    Column c;
    c.header = std::string(cell);
    std::string_view name = cell;
    std::optional<std::string_view> unit;
    if (const auto open = cell.find('['); open != std::string_view::npos) {
      const auto close = cell.find(']', open);
      if (close == std::string_view::npos || close + 1 != cell.size())
        throw std::invalid_argument("column '" + c.header + "': write the unit in brackets at the end, e.g. 'sigma [um]'");
      name = trim(cell.substr(0, open));
      unit = trim(cell.substr(open + 1, close - open - 1));
    }
    if (name == "model") {
      if (unit) throw std::invalid_argument("column '" + c.header + "': the model column has no unit");
      if (fixed.model) throw std::invalid_argument("column 'model' is also given on the command line (--model): give it in one place");
    } else {
      c.input = input_called(name);
      if (!c.input)
        throw std::invalid_argument("unknown column '" + std::string(name) + "' (known: " + known_columns() +
                                    "; units in brackets, e.g. 'rho [mm]')");
      if (fixed[*c.input])
        throw std::invalid_argument("column '" + std::string(name) + "' is also given on the command line (--" +
                                    std::string(name) + "): give it in one place");
      if (unit) {
        try {
          c.factor = units::unit_factor(*unit, input_dimension(*c.input));
        } catch (const units::UnitError& e) {
          throw std::invalid_argument("column '" + c.header + "': " + e.what());
        }
      }
    }
    for (const Column& before : columns)
      if (before.input == c.input)
        throw std::invalid_argument("column '" + std::string(name) + "' is given twice");
    columns.push_back(std::move(c));
  }
  return columns;
}

RowInputs parse_row(const std::vector<Column>& columns, const std::vector<std::string_view>& cells,
                    const RowInputs& fixed) {
  if (cells.size() != columns.size())
    throw std::invalid_argument("has " + std::to_string(cells.size()) + " cells, the header names " +
                                std::to_string(columns.size()));
  RowInputs row = fixed;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::string_view text = cells[k];
    if (text.empty()) continue;
    const Column& c = columns[k];
    if (!c.input) {
      row.model = std::string(text);
      continue;
    }
    std::optional<double> v;
    if (c.factor) {
      // The header's unit applies: the cell is a bare number (scaled with one rounding).
      v = datasets::parse_scaled_decimal(text, *c.factor);
      if (!v)
        throw std::invalid_argument("column '" + c.header + "': '" + std::string(text) +
                                    "' is not a number (the unit is in the header)");
    } else {
      // No unit in the header: a number with its unit, or a bare SI number, as on the command line.
      v = datasets::parse_scaled_decimal(text, 1.0);
      if (!v) {
        try {
          v = units::parse_quantity(text, input_dimension(*c.input));
        } catch (const units::UnitError& e) {
          throw std::invalid_argument("column '" + c.header + "': " + e.what());
        }
      }
    }
    row[*c.input] = *v;
  }
  return row;
}

}  // namespace roughsphere::batch
