#include "datasets_summary.hpp"

#include <cstdint>

#include <fmt/format.h>

#include <algorithm>

#include "datasets_truth.hpp"
#include "roughsphere/datasets/metadata_uncertainty.hpp"
#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"

namespace roughsphere::cli {
namespace {

struct Range {
  double min, max;
};
template <class F>
Range range_of(const std::vector<PointGroups>& g, F value) {
  Range r{value(g.front()), value(g.front())};
  for (const auto& p : g) r = {std::min(r.min, value(p)), std::max(r.max, value(p))};
  return r;
}

nlohmann::json optional_number(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

std::vector<std::string> quantities(const datasets::DataSet& s) {
  std::vector<std::string> q;
  if (s.has_contact_radius()) q.emplace_back("contact_radius");
  if (s.has_compliance()) q.emplace_back("compliance");
  return q;
}

}  // namespace

std::vector<PointGroups> point_groups(const datasets::DataSet& set) {
  std::vector<PointGroups> out;
  for (const double F : set.load_N) {
    const ContactParameters c = contact_of(set, F);
    const HertzResult h = hertz(c);
    const DimensionlessGroups g = groups_of(c, h);
    out.push_back({h.a_H_m, g.alpha, g.tau});
  }
  return out;
}

nlohmann::json set_summary_json(const datasets::DataSet& s) {
  const auto g = point_groups(s);
  const Range alpha = range_of(g, [](const PointGroups& p) { return p.alpha; });
  const Range tau = range_of(g, [](const PointGroups& p) { return p.tau; });
  const auto [lo, hi] = std::minmax_element(s.load_N.begin(), s.load_N.end());
  return {{"name", s.name},
          {"title", s.title},
          {"source", s.source},
          {"synthetic", s.synthetic},
          {"materials", s.materials},
          {"point_count", s.size()},
          {"quantities", quantities(s)},
          {"load_N", {{"min", *lo}, {"max", *hi}}},
          {"alpha", {{"min", alpha.min}, {"max", alpha.max}}},
          {"tau", {{"min", tau.min}, {"max", tau.max}}}};
}

nlohmann::json set_details_json(const datasets::DataSet& s, const std::string& file) {
  nlohmann::json j = set_summary_json(s);
  j["file"] = file;
  // null when the set gives only E' (Eprime_Pa is then the one it gave).
  const bool bodies = s.has_body_moduli();
  j["E1_Pa"] = bodies ? nlohmann::json(s.E1_Pa) : nlohmann::json(nullptr);
  j["nu1"] = bodies ? nlohmann::json(s.nu1) : nlohmann::json(nullptr);
  j["E2_Pa"] = bodies ? nlohmann::json(s.E2_Pa) : nlohmann::json(nullptr);
  j["nu2"] = bodies ? nlohmann::json(s.nu2) : nlohmann::json(nullptr);
  j["Eprime_given"] = s.Eprime_Pa.has_value();
  j["Eprime_Pa"] = contact_of(s, 1.0).Eprime_Pa;
  j["rho_m"] = s.rho_m;
  j["sigma_m"] = s.sigma_m;
  j["slope"] = s.slope;
  j["c1_Pa"] = optional_number(s.c1_Pa);
  j["c2"] = optional_number(s.c2);
  j["H_mic_Pa"] = optional_number(s.H_mic_Pa);
  j["mu"] = optional_number(s.mu);
  j["digitized"] = s.digitized;
  j["notes"] = s.notes;
  // The [uncertainty] table (input_uncertainty): null when the set gives none (unknown, nothing
  // invented); else key -> {"relative": fraction} or {"absolute": SI value, "unit": SI unit}.
  if (s.input_uncertainty) {
    nlohmann::json u = nlohmann::json::object();
    for (const auto& [key, v] : *s.input_uncertainty)
      u[key] = v.relative ? nlohmann::json{{"relative", v.value}}
                          : nlohmann::json{{"absolute", v.value}, {"unit", datasets::uncertainty_si_unit(key)}};
    j["input_uncertainty"] = std::move(u);
  } else {
    j["input_uncertainty"] = nullptr;
  }
  if (const auto& p = s.import_provenance)
    j["import"] = {{"utc", p->imported_utc},
                   {"roughsphere_version", p->roughsphere_version},
                   {"roughsphere_commit", p->roughsphere_commit},
                   {"source_file", p->source_file},
                   {"source_file_bytes", static_cast<std::uint64_t>(p->source_file_bytes)},
                   {"source_file_sha256", p->source_file_sha256},
                   {"source_units", p->source_units}};
  else
    j["import"] = nullptr;
  // The [uncertainty] table: each key's standard uncertainty, absolute (SI) or relative (a
  // fraction); null when the set has none (unknown, nothing invented).
  if (const auto& u = s.input_uncertainty) {
    j["input_uncertainty"] = nlohmann::json::object();
    for (const auto& [key, text] : *u) j["input_uncertainty"][key] = {{"value", text.value}, {"relative", text.relative}};
  } else {
    j["input_uncertainty"] = nullptr;
  }
  const auto g = point_groups(s);
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < s.size(); ++i) {
    nlohmann::json p{{"load_N", s.load_N[i]}, {"a_H_m", g[i].a_H_m}, {"alpha", g[i].alpha}, {"tau", g[i].tau}};
    if (s.has_contact_radius()) p["contact_radius_m"] = s.contact_radius_m[i];
    if (!s.contact_radius_uncertainty_m.empty()) p["contact_radius_uncertainty_m"] = s.contact_radius_uncertainty_m[i];
    if (s.has_compliance()) p["compliance_m"] = s.compliance_m[i];
    if (!s.compliance_uncertainty_m.empty()) p["compliance_uncertainty_m"] = s.compliance_uncertainty_m[i];
    points.push_back(std::move(p));
  }
  j["points"] = std::move(points);
  return j;
}

std::string set_summary_line(const datasets::DataSet& s) {
  const auto g = point_groups(s);
  const Range alpha = range_of(g, [](const PointGroups& p) { return p.alpha; });
  const Range tau = range_of(g, [](const PointGroups& p) { return p.tau; });
  std::string q = s.has_contact_radius() ? "a_L" : "";
  if (s.has_compliance()) q += q.empty() ? "kappa" : "+kappa";
  return fmt::format("  {:<26} {:<9} {:>3} pts  {:<9} alpha {:>8.3g} .. {:<8.3g} tau {:>7.4g} .. {:<7.4g}\n"
                     "    {}\n",
                     s.name, s.synthetic ? "synthetic" : "measured", s.size(), q, alpha.min, alpha.max,
                     tau.min, tau.max, s.source);
}

std::string set_details_text(const datasets::DataSet& s, const std::string& file) {
  std::string out = fmt::format("{} ({})\n  {}\n  source:    {}\n  synthetic: {}\n  materials: {}\n",
                                s.name, file, s.title, s.source, s.synthetic ? "true" : "false", s.materials);
  if (s.has_body_moduli())
    out += fmt::format("  E1 {:.6g} Pa, nu1 {:.6g}; E2 {:.6g} Pa, nu2 {:.6g}; E' {:.6g} Pa{}\n", s.E1_Pa,
                       s.nu1, s.E2_Pa, s.nu2, contact_of(s, 1.0).Eprime_Pa,
                       s.Eprime_Pa ? " (as given)" : "");
  else
    out += fmt::format("  E' {:.6g} Pa (as given; E1, nu1, E2, nu2 not given)\n", contact_of(s, 1.0).Eprime_Pa);
  out += fmt::format("  rho {:.6g} m, sigma {:.6g} m, m {:.6g}", s.rho_m, s.sigma_m, s.slope);
  if (s.c1_Pa) out += fmt::format(", c1 {:.6g} Pa, c2 {:.6g}", *s.c1_Pa, *s.c2);
  if (s.H_mic_Pa) out += fmt::format(", H_mic {:.6g} Pa", *s.H_mic_Pa);
  if (s.mu) out += fmt::format(", mu {:.6g}", *s.mu);
  out += "\n";
  if (!s.digitized.empty()) out += "  digitized: " + s.digitized + "\n";
  if (!s.notes.empty()) out += "  notes:     " + s.notes + "\n";
  out += "  input uncertainty: " +
         (!s.input_uncertainty ? std::string("not given (unknown)")
          : s.input_uncertainty->empty() ? std::string("none listed")
                                         : datasets::describe_uncertainties(*s.input_uncertainty)) +
         "\n";
  if (const auto& p = s.import_provenance)
    out += fmt::format("  imported:  {} by roughsphere {} (commit {}) from {} ({} bytes, SHA-256 {}); "
                       "columns as written: {}\n",
                       p->imported_utc, p->roughsphere_version, p->roughsphere_commit, p->source_file,
                       static_cast<std::uint64_t>(p->source_file_bytes), p->source_file_sha256,
                       p->source_units);
  out += fmt::format("  {:>12} {:>12} {:>10} {:>10} {:>12} {:>12} {:>12} {:>12}\n", "load [N]", "a_H [m]",
                     "alpha", "tau", "a_L [m]", "u(a_L) [m]", "kappa [m]", "u(kappa) [m]");
  const auto g = point_groups(s);
  auto cell = [](const std::vector<double>& v, std::size_t i) {
    return v.empty() ? fmt::format("{:>12}", "-") : fmt::format("{:>12.6g}", v[i]);
  };
  for (std::size_t i = 0; i < s.size(); ++i)
    out += fmt::format("  {:>12.6g} {:>12.6g} {:>10.4g} {:>10.4g} {} {} {} {}\n", s.load_N[i], g[i].a_H_m,
                       g[i].alpha, g[i].tau, cell(s.contact_radius_m, i),
                       cell(s.contact_radius_uncertainty_m, i), cell(s.compliance_m, i),
                       cell(s.compliance_uncertainty_m, i));
  return out;
}

}  // namespace roughsphere::cli
