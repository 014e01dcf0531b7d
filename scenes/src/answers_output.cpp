#include "roughsphere/scenes/answers_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace roughsphere::scenes {

namespace {

using Json = nlohmann::ordered_json;

Json optional_number(const std::optional<double>& x) { return x && std::isfinite(*x) ? Json(*x) : Json(nullptr); }

Json profile_json(const RadialProfile& p, const char* name) {
  Json j;
  j["r_m"] = p.r_m;
  j[name] = p.values;
  return j;
}

}  // namespace

nlohmann::ordered_json answers_to_json(const Scene& scene, const std::vector<CaseAnswer>& answers,
                               const std::string& envelope_source) {
  Json list = Json::array();
  std::map<std::string, int> served;
  double worst_bound = 0.0;
  int unusable = 0;
  for (const CaseAnswer& a : answers) {
    const SceneContact& sc = scene.contacts[a.contact_index];
    Json outputs = Json::object();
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
      outputs["pressure_profile"] = a.pressure_Pa ? profile_json(*a.pressure_Pa, "P_Pa") : Json(nullptr);
    if (sc.outputs.has(Output::bulk_deformation_profile))
      outputs["bulk_deformation_profile"] = a.omega_b_m ? profile_json(*a.omega_b_m, "omega_b_m") : Json(nullptr);
    if (sc.outputs.has(Output::real_area_fraction))
      outputs["real_area_ratio_profile"] =
          a.real_area_ratio ? profile_json(*a.real_area_ratio, "real_area_ratio") : Json(nullptr);
    ++served[std::string(model_name(a.selection.model))];
    if (a.selection.error_bound) worst_bound = std::max(worst_bound, *a.selection.error_bound);
    unusable += a.report.usable() ? 0 : 1;
    Json r;
    r["contact"] = a.contact_name;
    r["contact_index"] = a.contact_index;
    r["load_N"] = a.load_N;
    r["model"] = model_name(a.selection.model);
    r["error_bound"] = optional_number(a.selection.error_bound);
    r["tolerance"] = a.tolerance;
    r["selection"] = a.selection.note;
    r["status"] = to_string(a.report.status);
    r["message"] = a.report.message;
    r["alpha"] = a.groups.alpha;
    r["tau"] = a.groups.tau;
    r["h"] = a.h;
    r["outputs"] = outputs;
    list.push_back(std::move(r));
  }
  Json j;
  j["scene"] = scene.file;
  j["envelope"] = envelope_source;
  j["cases"] = answers.size();
  j["served_by"] = served;
  j["largest_error_bound"] = worst_bound;
  j["unusable"] = unusable;
  j["results"] = std::move(list);
  return j;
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
