#include "uncertainty_options.hpp"

#include "option_error.hpp"
#include "roughsphere/units/uncertainty_text.hpp"

namespace roughsphere::cli {

using units::Dimension;

namespace {

// Every input that can carry an uncertainty, its dimension and what it is.
struct InputOption {
  const char* name;
  Dimension dimension;
  const char* what;
};
const InputOption input_options[] = {
    {"rho", Dimension::length, "rho"},         {"rho1", Dimension::length, "rho1"},
    {"rho2", Dimension::length, "rho2"},       {"Eprime", Dimension::pressure, "E'"},
    {"E1", Dimension::pressure, "E1"},         {"nu1", Dimension::dimensionless, "nu1"},
    {"E2", Dimension::pressure, "E2"},         {"nu2", Dimension::dimensionless, "nu2"},
    {"sigma", Dimension::length, "sigma"},     {"m", Dimension::dimensionless, "the slope m"},
    {"F", Dimension::force, "the load F"},     {"c1", Dimension::pressure, "c1"},
    {"c2", Dimension::dimensionless, "c2"},    {"Hmic", Dimension::pressure, "H_mic"},
    {"mu", Dimension::dimensionless, "mu"},    {"eta", Dimension::per_area, "eta"},
    {"beta", Dimension::length, "beta"}};

}  // namespace

void UncertaintyCliOptions::register_on(CLI::App& c) {
  for (const InputOption& in : input_options)
    c.add_option(std::string("--u-") + in.name, u[in.name],
                 std::string("standard uncertainty of ") + in.what +
                     ": absolute with a unit or relative in % (e.g. 10%)");
  method_option = c.add_option("--uncertainty", method,
                               "propagation of the --u-NAME uncertainties: linear (first order, "
                               "GUM) | monte-carlo (GUM Supplement 1)")
                      ->check(CLI::IsMember({"linear", "monte-carlo"}))
                      ->capture_default_str();
  samples_option = c.add_option("--samples", samples, "monte-carlo: number of draws M (100..10^7)")
                       ->capture_default_str();
  seed_option = c.add_option("--seed", seed, "monte-carlo: seed of the draws (a whole number >= 0)")
                    ->check(  // "-1" would wrap to 2^64 - 1 silently
                        [](const std::string& text) {
                          return text.find_first_not_of("0123456789") == std::string::npos && !text.empty()
                                     ? std::string()
                                     : "'" + text + "' is not a whole number >= 0";
                        },
                        "INT >= 0")
                    ->capture_default_str();
}

bool UncertaintyCliOptions::requested() const {
  for (const auto& [name, text] : u)
    if (text) return true;
  return false;
}

void UncertaintyCliOptions::check() const {
  const bool given = method_option->count() || samples_option->count() || seed_option->count();
  if (given && !requested())
    throw OptionError(method_option->count() ? "--uncertainty"
                                             : (samples_option->count() ? "--samples" : "--seed"),
                      "needs at least one input uncertainty --u-NAME (e.g. --u-sigma 10%)");
  if (method == "linear" && (samples_option->count() || seed_option->count()))
    throw OptionError(samples_option->count() ? "--samples" : "--seed",
                      "applies to --uncertainty monte-carlo only");
  if (samples < 100 || samples > 10000000)
    throw OptionError("--samples", std::to_string(samples) + " is out of range: 100..10000000");
}

uncertainty::Problem UncertaintyCliOptions::problem(const std::string& model,
                                                    const ContactOptions& contact,
                                                    const ContactParameters& built,
                                                    const FullModelCliOptions& full,
                                                    const CompactOptions& compact) const {
  if (model == "extended")
    throw OptionError("--model", "extended: input uncertainties (--u-NAME) are propagated for hertz, compact, "
                                 "full and gt; not yet for the extended model (drop the --u-NAME options or "
                                 "choose one of those models)");
  uncertainty::Problem p;
  p.model = model == "hertz"     ? uncertainty::Model::hertz
            : model == "compact" ? uncertainty::Model::compact
            : model == "full"    ? uncertainty::Model::full
                                 : uncertainty::Model::gt;
  p.compact = compact;
  if (model == "full" || model == "gt") {
    p.full = full.options();
    p.full.profiles = false;  // the propagation needs no profiles
  }
  // The option text of each input the user gave (the slope also when taken from sigma).
  const std::map<std::string, const std::optional<std::string>*> given{
      {"rho", &contact.rho},   {"rho1", &contact.rho1}, {"rho2", &contact.rho2},
      {"Eprime", &contact.Eprime}, {"E1", &contact.E1}, {"nu1", &contact.nu1},
      {"E2", &contact.E2},     {"nu2", &contact.nu2},   {"sigma", &contact.sigma},
      {"m", &contact.slope},   {"F", &contact.load},    {"c1", &full.c1},
      {"c2", &full.c2},        {"Hmic", &full.Hmic},    {"mu", &full.mu},
      {"eta", &full.eta},      {"beta", &full.beta}};
  for (const InputOption& in : input_options) {
    const std::string name = in.name;
    const std::optional<std::string>& text = *given.at(name);
    const std::optional<std::string>& u_text = u.at(name);
    const std::string option = "--u-" + name;
    double value = 0.0;
    if (text) {
      value = parse_option("--" + name, *text, in.dimension);
    } else if (name == "m") {
      value = built.slope;  // Lambert-Fletcher's, from sigma
      p.slope_from_sigma = built.sigma_m > 0.0;
    } else {
      if (u_text)
        throw OptionError(option, "--" + name + " is not an input of this solve: give --" + name +
                                      " or drop " + option);
      continue;
    }
    double u_abs = 0.0;
    if (u_text) {
      units::UncertaintyText parsed;
      try {
        parsed = units::parse_uncertainty(*u_text, in.dimension);
      } catch (const units::UnitError& e) {
        throw OptionError(option, e.what());
      }
      if (const auto problem = units::standard_uncertainty_problem(parsed, value))
        throw OptionError(option, "'" + *u_text + "' " + *problem);
      u_abs = parsed.absolute_for(value);
    }
    p.inputs.push_back({name, value, u_abs});
  }
  return p;
}

}  // namespace roughsphere::cli
