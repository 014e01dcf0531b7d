#include "roughsphere/batch/batch_row.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "roughsphere/model/compact.hpp"
#include "roughsphere/model/extended.hpp"
#include "roughsphere/model/full_model.hpp"
#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"
#include "roughsphere/model/invalid_input.hpp"
#include "roughsphere/model/parameter_ranges.hpp"

namespace roughsphere::batch {

namespace {

/// The column a model parameter comes from, for messages ("sigma_m" -> "sigma").
std::string column_of(const std::string& parameter) {
  static constexpr std::pair<std::string_view, std::string_view> names[] = {
      {"rho_m", "rho"}, {"rho1_m", "rho1"}, {"rho2_m", "rho2"}, {"Eprime_Pa", "Eprime"},
      {"E1_Pa", "E1"},  {"E2_Pa", "E2"},    {"slope", "m"},     {"load_N", "F"},
      {"sigma_m", "sigma"}, {"c1_Pa", "c1"}, {"H_mic_Pa", "Hmic"}, {"eta_per_m2", "eta"},
      {"beta_m", "beta"}};
  for (const auto& [p, c] : names)
    if (p == parameter) return std::string(c);
  return parameter;
}

[[noreturn]] void missing(std::string_view what) { throw InvalidInput("", std::string("missing: ") + std::string(what)); }

double required(const RowInputs& row, Input i, std::string_view why) {
  if (!row[i]) missing(std::string(input_name(i)) + " (" + std::string(why) + ")");
  return *row[i];
}

/// The effective contact from a row, as `solve` builds it from its flags (contact_options.cpp):
/// rho or rho1 [rho2]; Eprime or E1 nu1 E2 nu2; sigma; F; m, else Lambert-Fletcher.
ContactParameters contact_of(const RowInputs& row) {
  ContactParameters p;
  if (row[Input::rho] && (row[Input::rho1] || row[Input::rho2]))
    throw InvalidInput("rho_m", "rho conflicts with rho1/rho2: give either rho or the radii");
  if (row[Input::rho]) {
    p.rho_m = *row[Input::rho];
  } else {
    const double r1 = required(row, Input::rho1, "give rho, or rho1 [rho2]");
    p.rho_m = effective_radius_m(r1, row[Input::rho2].value_or(std::numeric_limits<double>::infinity()));
  }
  const bool any_body = row[Input::E1] || row[Input::nu1] || row[Input::E2] || row[Input::nu2];
  if (row[Input::Eprime] && any_body)
    throw InvalidInput("Eprime_Pa", "Eprime conflicts with E1/nu1/E2/nu2: give one or the other");
  if (row[Input::Eprime]) {
    p.Eprime_Pa = *row[Input::Eprime];
  } else {
    const char* why = "give Eprime, or all of E1 nu1 E2 nu2";
    p.Eprime_Pa = effective_modulus_Pa({required(row, Input::E1, why), required(row, Input::nu1, why)},
                                       {required(row, Input::E2, why), required(row, Input::nu2, why)});
  }
  p.sigma_m = required(row, Input::sigma, "the RMS roughness");
  p.load_N = required(row, Input::F, "the normal load");
  if (row[Input::m])
    p.slope = *row[Input::m];
  else if (p.sigma_m > 0.0 && p.sigma_m <= ranges::sigma_m.hi)
    p.slope = lambert_fletcher_slope(p.sigma_m);
  validate(p);
  return p;
}

MicrohardnessParameters hardness_of(const RowInputs& row) {
  if (row[Input::Hmic] && (row[Input::c1] || row[Input::c2]))
    throw InvalidInput("H_mic_Pa", "Hmic conflicts with c1/c2: give a constant microhardness or c1 and c2");
  if (row[Input::Hmic]) {
    ranges::require(ranges::H_mic_Pa, *row[Input::Hmic], "Hmic");
    return MicrohardnessParameters::constant(*row[Input::Hmic]);
  }
  const char* why = "models full and extended need c1 and c2, or Hmic";
  const MicrohardnessParameters h{required(row, Input::c1, why), required(row, Input::c2, why)};
  ranges::require(ranges::c1_Pa, h.c1_Pa, "c1");
  ranges::require(ranges::c2, h.c2, "c2");
  return h;
}

GreenwoodTrippParameters summits_of(const RowInputs& row) {
  if (row[Input::mu] && (row[Input::eta] || row[Input::beta]))
    throw InvalidInput("mu", "mu conflicts with eta/beta: give mu or the summit density and radius");
  if (row[Input::mu]) return {*row[Input::mu], 0.0, 0.0};
  const char* why = "model gt needs mu, or eta and beta";
  return {0.0, required(row, Input::eta, why), required(row, Input::beta, why)};
}

FullModelOptions full_options_of(const RowInputs& row) {
  FullModelOptions o;
  if (row[Input::tolerance]) {
    ranges::require(ranges::tolerance, *row[Input::tolerance], "tolerance");
    o.tolerance = *row[Input::tolerance];
  }
  return o;
}

/// The contract fields every model's result shares by name (as cli/solution_summary.cpp reads them).
template <class Result>
RowOutputs outputs_of(const Result& r) {
  return {r.groups.alpha, r.groups.tau, r.hertz.a_H_m, r.hertz.P0_H_Pa, r.P0_Pa, r.P0_ratio,
          r.a_L_m,        r.a_L_ratio, r.gamma,        r.omega_b_edge_m, r.kappa_m, r.kappa_ratio};
}

template <class Result>
void take(RowResult& out, const Result& r) {
  out.status = std::string(to_string(r.report.status));
  out.message = r.report.message;
  if (r.report.status != Status::not_converged) out.outputs = outputs_of(r);
}

}  // namespace

RowResult solve_row(const RowInputs& row, std::size_t line, const std::string& default_model) {
  RowResult out;
  out.line = line;
  out.model = row.model.value_or(default_model);
  try {
    const ContactParameters contact = contact_of(row);
    out.inputs = contact;
    if (out.model == "compact") {
      take(out, compact_model(contact));
    } else if (out.model == "hertz") {
      const HertzResult h = hertz(contact);
      const DimensionlessGroups g = groups_of(contact, h);
      out.status = "converged";
      out.outputs = RowOutputs{g.alpha, g.tau, h.a_H_m, h.P0_H_Pa, h.P0_H_Pa, 1.0,
                               h.a_H_m, 1.0,   0.5,     h.omega_edge_m, h.kappa_H_m, 1.0};
    } else if (out.model == "extended") {
      take(out, extended_model(contact, hardness_of(row)));
    } else if (out.model == "full") {
      take(out, solve_plastic(contact, hardness_of(row), full_options_of(row)));
    } else if (out.model == "gt") {
      take(out, solve_greenwood_tripp(contact, summits_of(row), full_options_of(row)));
    } else {
      throw InvalidInput("model", "model '" + out.model + "' is not one of hertz, compact, extended, full, gt");
    }
  } catch (const InvalidInput& e) {
    out.status = "bad_input";
    const std::string column = column_of(e.parameter());
    out.message = column.empty() || column == "model" ? e.what() : "column " + column + ": " + e.what();
    out.outputs.reset();
  }
  // A number that is not finite is never reported as a result.
  if (out.outputs) {
    const RowOutputs& o = *out.outputs;
    for (double v : {o.alpha, o.tau, o.a_H_m, o.P0_H_Pa, o.P0_Pa, o.P0_ratio, o.a_L_m, o.a_L_ratio, o.gamma,
                     o.omega_b_edge_m, o.kappa_m, o.kappa_ratio})
      if (!std::isfinite(v)) {
        out.outputs.reset();
        if (out.status == "converged") {
          out.status = "not_converged";
          out.message = "the model returned a non-finite number";
        }
        break;
      }
  }
  return out;
}

namespace {

constexpr const char* output_columns[] = {
    "line",  "status",  "model",   "rho_m",   "Eprime_Pa", "sigma_m", "slope",       "load_N",
    "alpha", "tau",     "a_H_m",   "P0_H_Pa", "P0_Pa",     "P0_ratio", "a_L_m",      "a_L_ratio",
    "gamma", "omega_b_edge_m", "kappa_m", "kappa_ratio", "message"};

/// The shortest text that reads back to the same double (datasets::shortest_repr's form),
/// appended without a temporary string.
void append_number(std::string& out, double x) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, ec == std::errc() ? end : buf);
}

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  out += '"';
}

void append_csv_text(std::string& out, std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) {
    out += s;
    return;
  }
  out += '"';
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch == '\n' || ch == '\r' ? ' ' : ch;
  }
  out += '"';
}

}  // namespace

std::string output_header(OutputFormat format) {
  if (format == OutputFormat::jsonl) return "";
  std::string h;
  for (const char* c : output_columns) {
    if (!h.empty()) h += ',';
    h += c;
  }
  return h + '\n';
}

void append_row(const RowResult& r, OutputFormat format, std::string& out) {
  const std::optional<ContactParameters>& in = r.inputs;
  const std::optional<RowOutputs>& o = r.outputs;
  const double numbers[] = {
      in ? in->rho_m : 0, in ? in->Eprime_Pa : 0, in ? in->sigma_m : 0, in ? in->slope : 0, in ? in->load_N : 0,
      o ? o->alpha : 0, o ? o->tau : 0, o ? o->a_H_m : 0, o ? o->P0_H_Pa : 0, o ? o->P0_Pa : 0,
      o ? o->P0_ratio : 0, o ? o->a_L_m : 0, o ? o->a_L_ratio : 0, o ? o->gamma : 0,
      o ? o->omega_b_edge_m : 0, o ? o->kappa_m : 0, o ? o->kappa_ratio : 0};
  constexpr std::size_t input_numbers = 5;
  const auto present = [&](std::size_t k) { return k < input_numbers ? in.has_value() : o.has_value(); };
  if (format == OutputFormat::csv) {
    out += std::to_string(r.line);
    out += ',';
    out += r.status;
    out += ',';
    append_csv_text(out, r.model);
    for (std::size_t k = 0; k < std::size(numbers); ++k) {
      out += ',';
      if (present(k)) append_number(out, numbers[k]);  // absent: an empty cell
    }
    out += ',';
    append_csv_text(out, r.message);
  } else {
    out += "{\"line\":";
    out += std::to_string(r.line);
    out += ",\"status\":";
    append_json_string(out, r.status);
    out += ",\"model\":";
    append_json_string(out, r.model);
    for (std::size_t k = 0; k < std::size(numbers); ++k) {
      out += ",\"";
      out += output_columns[k + 3];
      out += "\":";
      if (present(k))
        append_number(out, numbers[k]);
      else
        out += "null";
    }
    out += ",\"message\":";
    append_json_string(out, r.message);
    out += '}';
  }
  out += '\n';
}

}  // namespace roughsphere::batch
