#include "full_model_options.hpp"

#include <map>

#include "contact_options.hpp"
#include "option_error.hpp"
#include "range_option.hpp"
#include "roughsphere/model/input_limits.hpp"

namespace roughsphere::cli {

using units::Dimension;

std::string full_option_for_parameter(const std::string& parameter) {
  static const std::map<std::string, std::string> names{
      {"c1_Pa", "--c1"},     {"c2", "--c2"},         {"mu", "--mu"},
      {"eta_per_m2", "--eta"}, {"beta_m", "--beta"}, {"tolerance", "--tolerance"},
      {"intervals", "--nodes"}};
  const auto it = names.find(parameter);
  return it == names.end() ? option_for_parameter(parameter) : it->second;
}

void FullModelCliOptions::register_on(CLI::App& c) {
  c.add_option("--c1", c1, "full, extended: Vickers microhardness coefficient c1 (Eq. 6), e.g. 6.27GPa");
  c.add_option("--c2", c2, "full, extended: Vickers microhardness exponent c2 (Eq. 6), in (-1, 0], e.g. -0.23");
  c.add_option("--Hmic", Hmic, "full, extended: constant microhardness instead of --c1 --c2, e.g. 3GPa");
  c.add_option("--mu", mu, "gt: Greenwood-Tripp mu = (8/3) sigma eta sqrt(2 rho beta)");
  c.add_option("--eta", eta, "gt: summit density eta (1/m^2, e.g. 1e10/m^2), with --beta");
  c.add_option("--beta", beta, "gt: summit radius beta (e.g. 20um), with --eta");
  c.add_option("--tolerance", tolerance,
               "full, gt: relative accuracy of P0', a_L', kappa' (default 1e-3; 1e-6..0.1)");
  c.add_option("--nodes", intervals, "full, gt: grid intervals, overriding --tolerance (8..20000, and at most --max-nodes)");
  c.add_option("--profile", profile,
               "full, gt: write the radial profiles to this CSV file (header: column and unit)");
  c.add_flag("--force", force, "overwrite an existing --profile file");
}

void FullModelCliOptions::check_used_by(const std::string& model) const {
  const bool numerical = model == "full" || model == "gt";
  auto refuse = [&](bool given, const char* option, const char* users) {
    if (given)
      throw OptionError(option, std::string("is used only with ") + users +
                                    " (the model is '" + model + "')");
  };
  refuse((c1 || c2 || Hmic) && model != "full" && model != "extended",
         c1 ? "--c1" : (c2 ? "--c2" : "--Hmic"), "--model full or extended");
  refuse((mu || eta || beta) && model != "gt", mu ? "--mu" : (eta ? "--eta" : "--beta"),
         "--model gt");
  refuse(tolerance && !numerical, "--tolerance", "--model full or gt");
  refuse(intervals.has_value() && !numerical, "--nodes", "--model full or gt");
  refuse(profile && !numerical, "--profile", "--model full or gt");
  refuse(force && !profile, "--force", "--profile");
}

MicrohardnessParameters FullModelCliOptions::hardness() const {
  if (Hmic && (c1 || c2))
    throw OptionError("--Hmic", "conflicts with --c1/--c2: give a constant microhardness or c1 and c2");
  // Each value is checked here against the table, so that a bad --Hmic is reported against
  // --Hmic (the model sees it as c1 with c2 = 0 and would name --c1).
  if (Hmic)
    return MicrohardnessParameters::constant(
        in_range("--Hmic", ranges::H_mic_Pa, parse_option("--Hmic", *Hmic, Dimension::pressure)));
  if (!c1 || !c2)
    throw OptionError(c1 ? "--c2" : "--c1",
                      "missing: --model full and extended need --c1 and --c2 (e.g. --c1 6.27GPa --c2 -0.23) or --Hmic");
  return {in_range("--c1", ranges::c1_Pa, parse_option("--c1", *c1, Dimension::pressure)),
          in_range("--c2", ranges::c2, parse_option("--c2", *c2, Dimension::dimensionless))};
}

GreenwoodTrippParameters FullModelCliOptions::summits() const {
  if (mu && (eta || beta))
    throw OptionError("--mu", "conflicts with --eta/--beta: give mu or the summit density and radius");
  if (mu) return {parse_option("--mu", *mu, Dimension::dimensionless), 0.0, 0.0};
  if (!eta || !beta)
    throw OptionError(eta ? "--beta" : (beta ? "--eta" : "--mu"),
                      "missing: --model gt needs --mu, or --eta and --beta");
  return {0.0, parse_option("--eta", *eta, Dimension::per_area),
          parse_option("--beta", *beta, Dimension::length)};
}

FullModelOptions FullModelCliOptions::options() const {
  FullModelOptions o;
  if (tolerance)
    o.tolerance = in_range("--tolerance", ranges::tolerance,
                           parse_option("--tolerance", *tolerance, Dimension::dimensionless));
  if (intervals && *intervals > 0)
    limits::require_within(limits::Kind::nodes, static_cast<std::uint64_t>(*intervals),
                           "--nodes " + std::to_string(*intervals));
  if (intervals) o.intervals = *intervals;
  o.profiles = profile.has_value();
  return o;
}

}  // namespace roughsphere::cli
