#include "roughsphere/scenes/answers_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace roughsphere::scenes {

namespace {

nlohmann::json optional_number(const std::optional<double>& x) {
  return x && std::isfinite(*x) ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

nlohmann::json profile_json(const RadialProfile& p, const char* name) {
  return {{"r_m", p.r_m}, {name, p.values}};
}

}  // namespace

nlohmann::json answers_to_json(const Scene& scene, const std::vector<CaseAnswer>& answers,
                               const std::string& envelope_source) {
  nlohmann::json list = nlohmann::json::array();
  std::map<std::string, int> served;
  double worst_bound = 0.0;
  int unusable = 0;
  for (const CaseAnswer& a : answers) {
    const SceneContact& sc = scene.contacts[a.contact_index];
    nlohmann::json outputs = nlohmann::json::object();
    // Only what was asked for appears; a requested output the model could not give is null.
    auto put = [&](Output o, const char* key, const std::optional<double>& v) {
      if (sc.outputs.has(o)) outputs[key] = optional_number(v);
    };
    put(Output::a_L, "a_L_m", a.a_L_m);
    put(Output::P0, "P0_Pa", a.P0_Pa);
    put(Output::gamma, "gamma", a.gamma);
    put(Output::kappa, "kappa_m", a.kappa_m);
    put(Output::real_area_fraction, "real_area_fraction", a.real_area_fraction);
    if (sc.outputs.has(Output::pressure_profile))
      outputs["pressure_profile"] = a.pressure_Pa ? profile_json(*a.pressure_Pa, "P_Pa") : nlohmann::json(nullptr);
    if (sc.outputs.has(Output::bulk_deformation_profile))
      outputs["bulk_deformation_profile"] = a.omega_b_m ? profile_json(*a.omega_b_m, "omega_b_m") : nlohmann::json(nullptr);
    if (sc.outputs.has(Output::real_area_fraction))
      outputs["real_area_ratio_profile"] =
          a.real_area_ratio ? profile_json(*a.real_area_ratio, "real_area_ratio") : nlohmann::json(nullptr);
    ++served[std::string(model_name(a.selection.model))];
    if (a.selection.error_bound) worst_bound = std::max(worst_bound, *a.selection.error_bound);
    unusable += a.report.usable() ? 0 : 1;
    list.push_back({{"contact", a.contact_name},
                    {"contact_index", a.contact_index},
                    {"load_N", a.load_N},
                    {"alpha", a.groups.alpha},
                    {"tau", a.groups.tau},
                    {"h", a.h},
                    {"model", model_name(a.selection.model)},
                    {"error_bound", optional_number(a.selection.error_bound)},
                    {"tolerance", a.tolerance},
                    {"selection", a.selection.note},
                    {"status", to_string(a.report.status)},
                    {"message", a.report.message},
                    {"outputs", outputs}});
  }
  return {{"scene", scene.file},
          {"envelope", envelope_source},
          {"cases", answers.size()},
          {"served_by", served},
          {"largest_error_bound", worst_bound},
          {"unusable", unusable},
          {"results", list}};
}

std::string answers_to_csv(const std::vector<CaseAnswer>& answers) {
  std::string out = "contact,load_N,alpha,tau,model,error_bound,status,a_L_m,P0_Pa,gamma,kappa_m,real_area_fraction\n";
  auto num = [](const std::optional<double>& x) { return x ? fmt::format("{:.10g}", *x) : std::string(); };
  for (const CaseAnswer& a : answers) {
    if (a.pressure_Pa || a.omega_b_m)
      throw std::invalid_argument("profiles cannot be written to CSV; use --out FILE.json");
    std::string name = a.contact_name;
    if (name.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char ch : name) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      name = q + "\"";
    }
    out += fmt::format("{},{:.10g},{:.6g},{:.6g},{},{},{},{},{},{},{},{}\n", name, a.load_N, a.groups.alpha,
                       a.groups.tau, model_name(a.selection.model), num(a.selection.error_bound),
                       to_string(a.report.status), num(a.a_L_m), num(a.P0_Pa), num(a.gamma), num(a.kappa_m),
                       num(a.real_area_fraction));
  }
  return out;
}

}  // namespace roughsphere::scenes
