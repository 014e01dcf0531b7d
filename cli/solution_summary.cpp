#include "solution_summary.hpp"

#include <fmt/format.h>

#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"

namespace roughsphere::cli {

SolutionSummary summarize_hertz(const ContactParameters& contact) {
  const HertzResult h = hertz(contact);
  const DimensionlessGroups g = groups_of(contact, h);
  SolutionSummary s;
  s.model = "hertz";
  s.inputs = contact;
  s.alpha = g.alpha;
  s.tau = g.tau;
  s.a_H_m = h.a_H_m;
  s.P0_H_Pa = h.P0_H_Pa;
  s.P0_Pa = h.P0_H_Pa;
  s.P0_ratio = 1.0;
  s.a_L_m = h.a_H_m;
  s.a_L_ratio = 1.0;
  s.gamma = 0.5;
  s.omega_b_edge_m = h.omega_edge_m;
  s.kappa_m = h.kappa_H_m;
  s.kappa_ratio = 1.0;
  return s;
}

SolutionSummary summarize_compact(const ContactParameters& contact, const CompactResult& r) {
  SolutionSummary s;
  s.model = "compact";
  s.report = r.report;
  s.inputs = contact;
  s.alpha = r.groups.alpha;
  s.tau = r.groups.tau;
  s.a_H_m = r.hertz.a_H_m;
  s.P0_H_Pa = r.hertz.P0_H_Pa;
  s.P0_Pa = r.P0_Pa;
  s.P0_ratio = r.P0_ratio;
  s.a_L_m = r.a_L_m;
  s.a_L_ratio = r.a_L_ratio;
  s.gamma = r.gamma;
  s.omega_b_edge_m = r.omega_b_edge_m;
  s.kappa_m = r.kappa_m;
  s.kappa_ratio = r.kappa_ratio;
  return s;
}

nlohmann::json to_json(const SolutionSummary& s) {
  nlohmann::json j;
  j["model"] = s.model;
  j["status"] = std::string(to_string(s.report.status));
  j["message"] = s.report.message;
  j["inputs"] = {{"rho_m", s.inputs.rho_m},
                 {"Eprime_Pa", s.inputs.Eprime_Pa},
                 {"sigma_m", s.inputs.sigma_m},
                 {"m", s.inputs.slope},
                 {"F_N", s.inputs.load_N}};
  j["alpha"] = s.alpha;
  j["tau"] = s.tau;
  j["a_H_m"] = s.a_H_m;
  j["P0_H_Pa"] = s.P0_H_Pa;
  j["P0_Pa"] = s.P0_Pa;
  j["P0_ratio"] = s.P0_ratio;
  j["a_L_m"] = s.a_L_m;
  j["a_L_ratio"] = s.a_L_ratio;
  j["gamma"] = s.gamma;
  j["omega_b_edge_m"] = s.omega_b_edge_m;
  j["kappa_m"] = s.kappa_m;
  j["kappa_ratio"] = s.kappa_ratio;
  for (const auto& [key, value] : s.diagnostics.items()) j[key] = value;
  return j;
}

std::string to_table(const SolutionSummary& s) {
  std::string out = fmt::format("model {}: {}{}\n", s.model, to_string(s.report.status),
                                s.report.message.empty() ? "" : " (" + s.report.message + ")");
  auto row = [&out](const char* name, double value, const char* unit) {
    out += fmt::format("  {:<26} {:>14.6g} {}\n", name, value, unit);
  };
  row("alpha (roughness)", s.alpha, "");
  row("tau = rho/a_H", s.tau, "");
  row("a_H (Hertz radius)", s.a_H_m, "m");
  row("P0_H (Hertz max pressure)", s.P0_H_Pa, "Pa");
  row("P0 (max pressure)", s.P0_Pa, "Pa");
  row("P0' = P0/P0_H", s.P0_ratio, "");
  row("a_L (contact radius)", s.a_L_m, "m");
  row("a_L' = a_L/a_H", s.a_L_ratio, "");
  row("gamma (profile exponent)", s.gamma, "");
  row("w_b(a_L) (edge deformation)", s.omega_b_edge_m, "m");
  row("kappa (compliance)", s.kappa_m, "m");
  row("kappa' = kappa/kappa_H", s.kappa_ratio, "");
  return out;
}

}  // namespace roughsphere::cli
