#pragma once
// Internal to the gates reader (gates.cpp, validation_gates.cpp): the parts of a [[gate]] table.
#include <string>
#include <toml.hpp>

#include "roughsphere/reports/validation_gates.hpp"

namespace roughsphere::reports {

/// What every [[gate]] names: model, quantity, set (present and strings, checked by the caller).
struct GateTarget {
  std::string model;
  Quantity quantity = Quantity::contact_radius;
  std::string set;
};

/// Reads model, quantity and set; throws std::runtime_error naming the file, line and key on an
/// unknown model or quantity or an empty set.
GateTarget read_gate_target(const toml::value& gate, const std::string& path);

/// Reads the row; throws std::runtime_error naming the file, line and key on an unknown key
/// (max_rms and reason belong to bound gates), a missing or mistyped one, an unknown model or
/// quantity, or a min_fraction_within outside [0, 1].
ValidationGateRow read_validation_gate(const toml::value& gate, const std::string& path);

}  // namespace roughsphere::reports
