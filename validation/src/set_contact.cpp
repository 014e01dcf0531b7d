#include "roughsphere/validation/set_contact.hpp"

#include "roughsphere/model/groups.hpp"
#include "roughsphere/model/hertz.hpp"

namespace roughsphere::validation {

ContactParameters contact_of(const datasets::DataSet& set, double load_N) {
  ContactParameters c;
  c.rho_m = set.rho_m;
  // A set may give E' directly (then it is the one used, also when E1, nu1, E2, nu2 are given).
  c.Eprime_Pa = set.Eprime_Pa ? *set.Eprime_Pa
                              : effective_modulus_Pa({set.E1_Pa, set.nu1}, {set.E2_Pa, set.nu2});
  c.sigma_m = set.sigma_m;
  c.slope = set.slope;
  c.load_N = load_N;
  return c;
}

std::optional<MicrohardnessParameters> hardness_of(const datasets::DataSet& set) {
  if (set.c1_Pa && set.c2) return MicrohardnessParameters{*set.c1_Pa, *set.c2};
  if (set.H_mic_Pa) return MicrohardnessParameters::constant(*set.H_mic_Pa);
  return std::nullopt;
}

std::vector<PointGroups> point_groups(const datasets::DataSet& set) {
  std::vector<PointGroups> out;
  out.reserve(set.size());
  for (const double F : set.load_N) {
    const ContactParameters c = contact_of(set, F);
    const HertzResult h = hertz(c);
    const DimensionlessGroups g = groups_of(c, h);
    out.push_back({h.a_H_m, h.kappa_H_m, g.alpha, g.tau});
  }
  return out;
}

std::vector<NormalisedPoint> normalised_points(const datasets::DataSet& set) {
  const std::vector<PointGroups> groups = point_groups(set);
  std::vector<NormalisedPoint> out;
  out.reserve(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    NormalisedPoint p;
    p.alpha = groups[i].alpha;
    p.tau = groups[i].tau;
    if (set.has_contact_radius()) p.a_L_ratio = set.contact_radius_m[i] / groups[i].a_H_m;
    if (set.has_compliance()) p.kappa_ratio = set.compliance_m[i] / groups[i].kappa_H_m;
    if (!set.contact_radius_uncertainty_m.empty())
      p.a_L_rel_uncertainty = set.contact_radius_uncertainty_m[i] / set.contact_radius_m[i];
    if (!set.compliance_uncertainty_m.empty())
      p.kappa_rel_uncertainty = set.compliance_uncertainty_m[i] / set.compliance_m[i];
    out.push_back(p);
  }
  return out;
}

}  // namespace roughsphere::validation
