#include "roughsphere/model/input_limits.hpp"

#include <cstdio>

#include "roughsphere/model/invalid_input.hpp"

namespace roughsphere::limits {
namespace {

// Defaults and costs measured on this machine (2 shared cores, Release build); each default
// keeps the run under about a minute. A limit bounds what one item costs times how many.
constexpr std::array<Limit, 6> kTable{{
    // CSV import reads about 13 MB/s: 256 MiB is about 20 s; the largest shipped input is 0.6 MB.
    {Kind::file_size, "--max-file-size", "byte", std::uint64_t{256} << 20, 1.0 / 13e6, 1,
     "bytes of one input file (CSV, TOML, JSON, HDF5)"},
    // Rows of a table read or computed: `datasets import` of 1e5 rows (4 cells each) took 1.8 s,
    // 18 us a row, so 2e6 rows are about 36 s. Also an HDF5 file's points (report, fit,
    // validate) and a sweep's grid cases (costed per case by the sweep itself).
    {Kind::rows, "--max-rows", "row", 2000000, 18e-6, 1,
     "rows of an input table (import, fit, report, validate) and cases of a sweep grid"},
    // Cells of a CSV (rows x columns): the same import, 4.5 us a cell; 1e7 cells about 45 s.
    {Kind::cells, "--max-cells", "cell", 10000000, 4.5e-6, 1, "cells (rows x columns) of an input CSV"},
    // Contact cases of a scene (each contact times its loads): reading one (0.12 ms before the
    // linear reader) and serving it by Hertz or the compact model; a case the full model serves
    // costs about 25 ms more (bearing-ball example: 8 cases in 0.2 s over start-up), so the
    // estimate is a lower bound there.
    {Kind::contacts, "--max-contacts", "contact", 100000, 0.5e-3, 1,
     "contacts of a scene file (each load of a contact counts)"},
    // Eq. 19's quadrature for fit --correlation eq20: 200 points took 0.69 s, 2000 took 0.90 s,
    // 0.12 ms a P0' value; 1e5 points are about 12 s (the fit itself grows with them too).
    {Kind::quadrature_points, "--max-quadrature-points", "point", 100000, 0.12e-3, 1,
     "P0' values of fit's Eq. 19 quadrature (--quadrature-points)"},
    // The full model's grid: dense influence matrices, time grows as N^2 (solve --model full
    // --nodes 500, 1000, 2000: 1.8, 6.7, 24.5 s, so 6.1 us x N^2); 3000 intervals about 55 s.
    // The model's own hard bound stays [8, 20000] (memory: a 20000^2 matrix is 3.2 GB).
    {Kind::nodes, "--max-nodes", "node", 3000, 6.1e-6, 2,
     "grid intervals of the full and Greenwood-Tripp models (--nodes)"},
}};

std::array<std::uint64_t, 6> initial_values() {
  std::array<std::uint64_t, 6> v{};
  for (const Limit& l : kTable) v[static_cast<std::size_t>(l.kind)] = l.default_value;
  return v;
}

std::array<std::uint64_t, 6>& values() {
  static std::array<std::uint64_t, 6> v = initial_values();
  return v;
}

std::string seconds_text(double s) {
  char buf[64];
  if (s >= 1.0) std::snprintf(buf, sizeof buf, "%.3g s", s);
  else if (s >= 1e-3) std::snprintf(buf, sizeof buf, "%.3g ms", s * 1e3);
  else if (s >= 1e-6) std::snprintf(buf, sizeof buf, "%.3g us", s * 1e6);
  else std::snprintf(buf, sizeof buf, "%.3g ns", s * 1e9);
  return buf;
}

}  // namespace

const std::array<Limit, 6>& table() { return kTable; }
const Limit& limit(Kind kind) { return kTable[static_cast<std::size_t>(kind)]; }
std::uint64_t value(Kind kind) { return values()[static_cast<std::size_t>(kind)]; }
void set_value(Kind kind, std::uint64_t v) { values()[static_cast<std::size_t>(kind)] = v; }
void reset_values() { values() = initial_values(); }

std::string about(double seconds) {
  char buf[64];
  if (seconds >= 3600.0 * 24) std::snprintf(buf, sizeof buf, "about %.3g days", seconds / 86400.0);
  else if (seconds >= 3600.0) std::snprintf(buf, sizeof buf, "about %.3g h", seconds / 3600.0);
  else if (seconds >= 60.0) std::snprintf(buf, sizeof buf, "about %.3g min", seconds / 60.0);
  else std::snprintf(buf, sizeof buf, "about %.2g s", seconds);
  return buf;
}

std::string over_limit_message(Kind kind, std::uint64_t count, std::string_view context,
                               double seconds_per_item) {
  const Limit& l = limit(kind);
  const double cost = seconds_per_item > 0.0 ? seconds_per_item : l.seconds_per_item;
  const double n = static_cast<double>(count);
  const std::string basis = l.exponent == 2 ? seconds_text(cost) + " x " + std::string(l.item) + "s^2"
                                            : seconds_text(cost) + " per " + std::string(l.item);
  return std::string(context) + " would take " + about(l.exponent == 2 ? cost * n * n : cost * n) +
         " (estimate: " + basis + "); the limit is " +
         std::string(l.flag) + " " + std::to_string(value(kind)) + "; raise it to run anyway";
}

void require_within(Kind kind, std::uint64_t count, std::string_view context, double seconds_per_item) {
  if (count > value(kind))
    throw InvalidInput(std::string(limit(kind).flag),
                       over_limit_message(kind, count, context, seconds_per_item));
}

}  // namespace roughsphere::limits
