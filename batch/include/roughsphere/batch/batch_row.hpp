#pragma once
// Solves one row of a contact table with its model and writes the result as one CSV or JSON line.
// A row whose inputs are wrong is a result too (status "bad_input", with the reason), so a table
// of a million contacts is not stopped by one typo.
#include <optional>
#include <string>

#include "roughsphere/batch/batch_inputs.hpp"
#include "roughsphere/model/contact.hpp"

namespace roughsphere::batch {

/// The contract outputs of `solve --json` (SI units), for one row.
struct RowOutputs {
  double alpha = 0, tau = 0;
  double a_H_m = 0, P0_H_Pa = 0;
  double P0_Pa = 0, P0_ratio = 0;
  double a_L_m = 0, a_L_ratio = 0;
  double gamma = 0;
  double omega_b_edge_m = 0;
  double kappa_m = 0, kappa_ratio = 0;
};

struct RowResult {
  std::size_t line = 0;        ///< 1-based line of the input file (the header is line 1)
  std::string status;          ///< converged | not_converged | outside_validity | bad_input
  std::string message;         ///< why, when not converged; the bad input's reason
  std::string model;
  std::optional<ContactParameters> inputs;  ///< SI, once they were valid
  std::optional<RowOutputs> outputs;        ///< when the model produced numbers (converged or outside_validity)

  bool bad_input() const { return status == "bad_input"; }
  bool converged() const { return status == "converged"; }
};

/// Runs the row's model (default `default_model` when the row and the command line name none).
/// Never throws for a user's mistake: a bad value becomes status bad_input with the message from
/// the parameter-range table, naming the column.
RowResult solve_row(const RowInputs& row, std::size_t line, const std::string& default_model);

enum class OutputFormat { csv, jsonl };

/// The output's first line (CSV: the column names; JSON lines: nothing).
std::string output_header(OutputFormat format);
/// Appends the row's line (with '\n') in the format.
void append_row(const RowResult& row, OutputFormat format, std::string& out);

}  // namespace roughsphere::batch
