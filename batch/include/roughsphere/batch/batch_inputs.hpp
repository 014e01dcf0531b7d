#pragma once
// The inputs of one row of a contact table (`roughsphere solve --batch`): which quantity each
// column holds, in which unit (named in the header: `rho [mm], Eprime [GPa], sigma [um], F [N]`),
// and the values a row gives, in SI. Values a user fixes for every row (the command line's
// flags) are the same RowInputs, parsed once.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roughsphere/units/units.hpp"

namespace roughsphere::batch {

/// The numeric inputs a row can give, named as the CLI's flags without the dashes.
enum class Input : std::size_t {
  rho, rho1, rho2, Eprime, E1, nu1, E2, nu2, sigma, m, F, c1, c2, Hmic, mu, eta, beta, tolerance,
  count
};
inline constexpr std::size_t input_count = static_cast<std::size_t>(Input::count);

/// "rho", "Eprime", ... (the column and flag name) and its dimension.
std::string_view input_name(Input input);
units::Dimension input_dimension(Input input);
/// The input called `name`, or nullopt.
std::optional<Input> input_called(std::string_view name);

/// One row's inputs, SI; an absent value is not given (the model's default, or an error if required).
struct RowInputs {
  std::array<std::optional<double>, input_count> values{};
  std::optional<std::string> model;  ///< hertz | compact | extended | full | gt

  const std::optional<double>& operator[](Input i) const { return values[static_cast<std::size_t>(i)]; }
  std::optional<double>& operator[](Input i) { return values[static_cast<std::size_t>(i)]; }
};

/// One column of the table: the input it holds (or the model name) and the unit of its cells.
struct Column {
  std::optional<Input> input;  ///< nullopt: the `model` column
  std::string header;          ///< as written, for messages ("sigma [um]")
  std::optional<double> factor;  ///< to SI, when the header names a unit; else cells may carry units
};

/// Splits one CSV line into cells (commas; spaces around a cell are dropped; a trailing '\r' too).
/// Quoting is not part of the format: no input needs a comma.
void split_cells(std::string_view line, std::vector<std::string_view>& cells);

/// Reads the header line. Throws std::invalid_argument with a message naming the column on an
/// unknown name (listing the known ones), a unit that does not fit the input's dimension, a column
/// given twice, or a column that `fixed` (the command line) also sets.
std::vector<Column> parse_header(std::string_view header_line, const RowInputs& fixed);

/// The row's inputs: `fixed` with the row's cells added. Throws std::invalid_argument naming the
/// column and the cell's text on a cell that is not a number in the column's unit, or a wrong
/// number of cells. An empty cell is "not given".
RowInputs parse_row(const std::vector<Column>& columns, const std::vector<std::string_view>& cells,
                    const RowInputs& fixed);

}  // namespace roughsphere::batch
