#pragma once
// The one table of input-size limits a user can raise (issue 13): each a `--max-NAME` flag with a
// default that keeps a run under about a minute here. A size over its limit is refused before
// any work with the estimated time and the flag to raise ("fit --quadrature-points 2000000000
// would take about 2.78 days (estimate: 120 us per point); the limit is
// --max-quadrature-points 100000; raise it to run anyway").
//
// Part of the leaf library roughsphere::parameter_ranges (no dependencies), beside the table of
// parameter ranges: the data sets, the model's callers, scenes, fitting and the CLI all read the
// same limits. A streaming reader (solve --batch) simply does not call require_within for rows.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace roughsphere::limits {

enum class Kind { file_size, rows, cells, contacts, quadrature_points, nodes };
inline constexpr std::size_t kind_count = 6;

/// One limit: its flag, what it counts, its default and the measured cost of one item.
struct Limit {
  Kind kind;
  std::string_view flag;        ///< "--max-rows"
  std::string_view item;        ///< singular noun of one counted item ("row")
  std::uint64_t default_value;  ///< keeps the run under about a minute (see seconds_per_item)
  double seconds_per_item;      ///< measured here (2 cores, shared); the estimate's basis
  int exponent;                 ///< time = seconds_per_item * count^exponent (nodes: 2, dense matrices)
  std::string_view counts;      ///< what is counted, for --help and the README
};

/// The table, in the order of Kind.
const std::array<Limit, 6>& table();
const Limit& limit(Kind kind);

/// The value in force (the default until set_value; the CLI sets it once from its flags).
std::uint64_t value(Kind kind);
void set_value(Kind kind, std::uint64_t value);
/// Back to the defaults (tests).
void reset_values();

/// "about 3.5 min" / "about 12 s" for a duration in seconds.
std::string about(double seconds);

/// The refusal: "CONTEXT would take about T (estimate: C per ITEM); the limit is FLAG N; raise it
/// to run anyway". `seconds_per_item` overrides the table's cost when the caller knows better
/// (a value <= 0 uses the table's).
std::string over_limit_message(Kind kind, std::uint64_t count, std::string_view context,
                               double seconds_per_item = 0.0);

/// Throws roughsphere::InvalidInput (parameter: the flag, e.g. "--max-rows") with
/// over_limit_message when count > value(kind). `context` says what was asked
/// ("fit --quadrature-points 2000000000", "data.csv has 3000000 rows").
void require_within(Kind kind, std::uint64_t count, std::string_view context,
                    double seconds_per_item = 0.0);

}  // namespace roughsphere::limits
