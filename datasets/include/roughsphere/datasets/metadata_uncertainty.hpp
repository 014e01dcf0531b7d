#pragma once
// The `[uncertainty]` table of a data set's metadata (issue 14): standard uncertainties of the
// set's inputs under the metadata's own key names (sigma, m, rho, E1, nu1, E2, nu2, c1, c2, H_mic,
// mu, Eprime) plus `load`, each absolute with a unit ("0.1 um", "5 GPa", a bare SI number) or
// relative in percent ("10 %"). A set without the table has unknown input uncertainties: nothing
// is invented. The import puts it in DataSet::input_uncertainty; the store keeps it as the text
// attribute `input_uncertainty` ("sigma = 10 %; c1 = 500000000"), the export as the table again.
#include <map>
#include <string>
#include <vector>
#include <toml.hpp>

#include "roughsphere/units/uncertainty_text.hpp"

namespace roughsphere::datasets {

struct DataSet;

/// The set's inputs by the metadata's key names (sigma, rho, E1, ..., load: the smallest load), SI,
/// for checking the [uncertainty] table against them (dataset.cpp).
std::map<std::string, double> nominal_values_SI(const DataSet& set);

struct InputUncertainties {
  std::map<std::string, units::UncertaintyText> u;  ///< key -> as written (absolute SI or fraction)
  std::map<std::string, std::size_t> line;          ///< key -> line in the metadata file
};

/// The keys an [uncertainty] table accepts, for messages: "sigma, m, rho, ...".
std::string uncertainty_keys();

/// The SI unit of key's absolute uncertainty: "m", "Pa", "N", or "" (dimensionless or unknown key).
std::string uncertainty_si_unit(const std::string& key);

/// "sigma = 10 %, rho = 1e-05 m" for a reader (`datasets show`); "" for an empty map.
std::string describe_uncertainties(const std::map<std::string, units::UncertaintyText>& u);

/// Reads the [uncertainty] table `table` of metadata file `file`. Throws DataError(file, line, ...)
/// for a non-table, an unknown key (naming the known ones), a value of the wrong type, unit or
/// dimension, a negative or non-finite value, and a relative uncertainty of 100 % or more.
InputUncertainties read_uncertainty_table(const toml::value& table, const std::string& file);

/// The problems of a set of input uncertainties (unknown key, negative or non-finite value,
/// relative >= 100 %), one line each; empty when valid (dataset.cpp's validation_errors).
std::vector<std::string> input_uncertainty_errors(const std::map<std::string, units::UncertaintyText>& u);

/// An absolute uncertainty as large as its value, or larger (1 km on a 12.7 mm radius), refused
/// as the relative one of 100 % or more is: one line per key of `u` whose value in `nominal_SI`
/// (key -> the set's value, SI; a zero value is not checked) is not above its uncertainty.
std::vector<std::string> uncertainty_value_errors(const std::map<std::string, units::UncertaintyText>& u,
                                                  const std::map<std::string, double>& nominal_SI);

/// "sigma = 10 %; c1 = 500000000" (absolute in SI, shortest round-trip digits) and back; the
/// reader throws DataError(file, 0, ...) naming `where` on text it did not write.
std::string to_uncertainty_text(const std::map<std::string, units::UncertaintyText>& u);
std::map<std::string, units::UncertaintyText> read_uncertainty_text(const std::string& text,
                                                                    const std::string& file,
                                                                    const std::string& where);

/// The [uncertainty] table of an exported metadata file ("" for none).
std::string to_uncertainty_toml(const std::map<std::string, units::UncertaintyText>& u);

}  // namespace roughsphere::datasets
