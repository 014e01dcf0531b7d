#pragma once
// Internal to the gates reader: one [[gate]] table with kind = "validation" (docs/gates.md).
#include <string>
#include <toml.hpp>

#include "roughsphere/reports/validation_gates.hpp"

namespace roughsphere::reports {

/// Reads the row; throws std::runtime_error naming the file, line and key on an unknown key
/// (max_rms and reason belong to bound gates), a missing or mistyped one, an unknown model or
/// quantity, or a min_fraction_within outside [0, 1].
ValidationGateRow read_validation_gate(const toml::value& gate, const std::string& path);

}  // namespace roughsphere::reports
