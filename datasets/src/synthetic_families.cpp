// The families of the shipped synthetic sets. They imitate the *kind* of experiment that Tsukada &
// Anno (TA), Greenwood, Johnson & Matsubara (GJM) and Kagami, Yamada & Hatazawa (KYH) did -- a
// smooth steel sphere pressed on rough steel and copper plates, radius measured for every load,
// compliance for some specimens -- but none of their numbers: no public digitized copy of those
// measurements exists, and these sets say they are synthetic.
//
// Together the loads, radii and roughnesses cover alpha from about 0.008 to 20 and tau from about 36 to 2000
// (Hertz estimates with E' of the pair; `roughsphere datasets list` prints each set's range).
// Loads are capped where the full plastic model leaves its validity: with c2 < 0 the pressure an
// asperity layer can carry has a maximum (at lambda*), so a Hertz pressure approaching the
// microhardness (above about 2 GPa for the steel plates, 0.7 GPa for the copper ones) has no valid
// solution; the generator refuses such a point rather than ship it, and these loads avoid them.
//
// Inputs and their provenance:
// - Steel: E = 207 GPa, nu = 0.3; copper: E = 119 GPa, nu = 0.33 (typical handbook values).
// - Slope m from Lambert & Fletcher, m = 0.076 (sigma / 1 um)^0.52 (docs/equations.md sec. 3),
//   evaluated once and rounded to 3 significant digits (a literal, so no libm call is involved).
// - Microhardness of a steel plate: c1 = 6.27 GPa, c2 = -0.23, values often quoted for AISI 304
//   (docs/equations.md sec. 7: not verified). For the copper plates: c1 = 1.0 GPa, c2 = -0.1, a round
//   illustrative value of plausible magnitude, not a measured one. The paper finds the effect of
//   E'/H_mic on the results small.
// - Greenwood-Tripp families: mu = 4 and mu = 17, the ends of the range over which the paper
//   compares its trend with Greenwood-Tripp.
// - The drawn-inputs family (issue 14; file synthetic-full-drawn-inputs.h5): three specimens of
//   each of two families above, whose true sigma, m and c1 are drawn per set (InputDraws,
//   generator.hpp) while the set states the nominal values and, as its [uncertainty], the
//   relative standard uncertainties: sigma 10 % (a profilometer's roughness over a few traces),
//   m 15 % (the slope depends on the sampling interval; Lambert-Fletcher's correlation scatters
//   more), c1 10 % (microhardness from a few Vickers indents). Round illustrative values, stated
//   as such: the family shows the validation with input uncertainty at work.
#include "roughsphere/datasets/generator.hpp"
#include "roughsphere/datasets/number_format.hpp"

namespace roughsphere::datasets {
namespace {

enum class Plate { steel, copper };

SyntheticFamily family(const char* name, Plate plate, double rho_mm, double sigma_um, double slope,
                       std::vector<double> loads_N, bool compliance, const char* truth = "full",
                       std::optional<double> mu = std::nullopt) {
  SyntheticFamily f;
  DataSet& s = f.specimen;
  s.name = name;
  const bool steel = plate == Plate::steel;
  const std::string rho = shortest_repr(rho_mm), sigma = shortest_repr(sigma_um);
  s.title = std::string("Synthetic (TA/GJM/KYH style): smooth steel sphere, rho ") + rho +
            " mm, on a rough " + (steel ? "steel" : "copper") + " plate, sigma " + sigma + " um" +
            (mu ? ", Greenwood-Tripp mu " + shortest_repr(*mu) : std::string());
  s.materials = steel ? "steel sphere (smooth) / steel plate (rough)"
                      : "steel sphere (smooth) / copper plate (rough)";
  s.E1_Pa = 207e9;
  s.nu1 = 0.3;
  s.E2_Pa = steel ? 207e9 : 119e9;
  s.nu2 = steel ? 0.3 : 0.33;
  s.rho_m = rho_mm / 1000.0;
  s.sigma_m = sigma_um / 1e6;
  s.slope = slope;
  s.c1_Pa = steel ? 6.27e9 : 1.0e9;
  s.c2 = steel ? -0.23 : -0.1;
  s.mu = mu;
  s.notes = steel ? "Microhardness c1, c2: values often quoted for AISI 304 (not verified)."
                  : "Microhardness c1, c2: illustrative round values for copper, not measured.";
  s.notes += " Slope m: Lambert-Fletcher, 0.076 (sigma/1um)^0.52, 3 digits.";
  f.truth = truth;
  f.load_N = std::move(loads_N);
  f.measure_compliance = compliance;
  return f;
}

SyntheticFamily drawn(SyntheticFamily f, const char* suffix) {
  f.specimen.name = "di-" + f.specimen.name + "-" + suffix;
  f.specimen.title = "Synthetic, inputs drawn per set (sigma, m, c1): " + f.specimen.title.substr(f.specimen.title.find(": ") + 2) +
                     " (specimen " + suffix + ")";
  f.drawn_inputs = InputDraws{0.10, 0.15, 0.10};
  f.file_suffix = "-drawn-inputs";
  return f;
}

}  // namespace

const std::vector<SyntheticFamily>& shipped_families() {
  static const std::vector<SyntheticFamily> families = [] {
    const Plate st = Plate::steel, cu = Plate::copper;
    std::vector<SyntheticFamily> list{
        // Near-Hertz: smooth surfaces, heavy loads (alpha about 0.008 to 0.4).
        family("ss-r2.5mm-s0.1um", st, 2.5, 0.1, 0.0230, {1, 2, 5, 10, 20}, false),
        family("ss-r25mm-s0.1um", st, 25.0, 0.1, 0.0230, {50, 100, 200, 500, 1000}, false),
        family("sc-r25mm-s0.2um", cu, 25.0, 0.2, 0.0329, {5, 10, 20, 50, 100}, false),
        // Transition (alpha about 0.06 to 8).
        family("ss-r6.35mm-s0.4um", st, 6.35, 0.4, 0.0472, {2, 5, 10, 20, 50, 100}, false),
        family("ss-r12.7mm-s1.2um", st, 12.7, 1.2, 0.0836, {1, 2, 5, 10, 20, 50, 100, 200}, true),
        family("sc-r12.7mm-s1.5um", cu, 12.7, 1.5, 0.0938, {1, 2, 5, 10, 20, 50, 100}, true),
        // Rough (alpha up to about 20); large radii give the high tau.
        family("ss-r25mm-s3um", st, 25.0, 3.0, 0.135, {2, 5, 10, 20, 50, 100, 200, 500}, true),
        family("ss-r50mm-s8um", st, 50.0, 8.0, 0.224, {10, 20, 50, 100, 200, 500, 1000}, false),
        family("sc-r25mm-s6um", cu, 25.0, 6.0, 0.193, {3, 5, 10, 20, 50, 100, 200}, true),
        family("sc-r38mm-s10um", cu, 38.0, 10.0, 0.252, {10, 20, 50, 100, 200, 500}, false),
        family("ss-r100mm-s0.5um", st, 100.0, 0.5, 0.0530, {0.2, 0.5, 1, 2, 5, 10, 20, 50}, false),
        // Elastic asperities for comparison across asperity physics (Greenwood-Tripp).
        family("gt-mu4-ss-r12.7mm-s2um", st, 12.7, 2.0, 0.109, {1, 2, 5, 10, 20, 50, 100}, true,
               "greenwood-tripp", 4.0),
        family("gt-mu17-ss-r25mm-s0.5um", st, 25.0, 0.5, 0.0530, {1, 2, 5, 10, 20, 50, 100, 200}, false,
               "greenwood-tripp", 17.0),
    };
    // Inputs drawn per set: three specimens each of a steel and a copper transition family.
    const SyntheticFamily steel = family("ss-r12.7mm-s1.2um", st, 12.7, 1.2, 0.0836, {1, 2, 5, 10, 20, 50, 100}, true);
    const SyntheticFamily copper = family("sc-r25mm-s6um", cu, 25.0, 6.0, 0.193, {3, 5, 10, 20, 50, 100}, true);
    for (const char* specimen : {"a", "b", "c"}) {
      list.push_back(drawn(steel, specimen));
      list.push_back(drawn(copper, specimen));
    }
    return list;
  }();
  return families;
}

}  // namespace roughsphere::datasets
