#include "roughsphere/model/normal_moments.hpp"

#include <cmath>
#include <iterator>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/normal_moment_table.hpp"
#include "roughsphere/model/tanh_sinh.hpp"

namespace roughsphere {

namespace {

constexpr double table_lo = normal_moment_table_lo, table_hi = normal_moment_table_hi,
                 table_step = normal_moment_table_step;
static_assert(normal_moment_table_size == 1 + static_cast<std::size_t>((table_hi - table_lo) / table_step));

// The generated values (scripts/generate_normal_moment_table.sh), exact as hexadecimal floats.
constexpr NormalMomentNode shipped_nodes[] = {
#include "normal_moment_3_2_table.inc"
};
static_assert(std::size(shipped_nodes) == normal_moment_table_size);

}  // namespace

const NormalMomentNode* shipped_normal_moment_table() { return shipped_nodes; }

namespace {

// E[(X + H)^n] for X standard normal and large H, by the binomial series over the even moments:
// H^n sum_k C(n, 2k) (2k-1)!! H^{-2k} (asymptotic; the terms are summed while they shrink).
double shifted_moment(double n, double H) {
  const double inv2 = 1.0 / (H * H);
  double term = 1.0, sum = 1.0, binom = 1.0, dfact = 1.0, power = 1.0;
  for (int k = 1; k < 30; ++k) {
    const double j = 2.0 * k;
    binom *= (n - (j - 2.0)) * (n - (j - 1.0)) / ((j - 1.0) * j);  // C(n, 2k)
    dfact *= (j - 1.0);                                             // (2k-1)!!
    power *= inv2;
    const double next = binom * dfact * power;
    if (std::abs(next) > std::abs(term) || std::abs(next) < 1e-17 * std::abs(sum)) break;
    term = next;
    sum += term;
  }
  return std::pow(H, n) * sum;
}

}  // namespace

NormalMoment normal_moment_3_2(double h) {
  NormalMoment out;
  if (h >= table_hi) return out;
  if (h < table_lo) {
    out.value = shifted_moment(1.5, -h);
    out.derivative = -1.5 * shifted_moment(0.5, -h);
    return out;
  }
  const NormalMomentNode* t = shipped_nodes;
  const double u = (h - table_lo) / table_step;
  int i = static_cast<int>(u);
  if (i >= static_cast<int>(normal_moment_table_size) - 1) i = static_cast<int>(normal_moment_table_size) - 2;
  const double s = u - i, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite on the cell [i, i+1] from G, G', G'' at both ends (error ~ step^6).
  const double D = table_step, D2 = D * D;
  const double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, H1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double H2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5), H3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double H4 = -4 * s3 + 7 * s4 - 3 * s5, H5 = 0.5 * (s3 - 2 * s4 + s5);
  const double E0 = -30 * s2 + 60 * s3 - 30 * s4, E1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  const double E2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4), E3 = -E0;
  const double E4 = -12 * s2 + 28 * s3 - 15 * s4, E5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  const NormalMomentNode &a = t[i], &b = t[i + 1];
  const double G = H0 * a.g + H1 * D * a.dg + H2 * D2 * a.d2g + H3 * b.g + H4 * D * b.dg + H5 * D2 * b.d2g;
  const double dG = (E0 * a.g + E3 * b.g) / D + E1 * a.dg + E4 * b.dg + D * (E2 * a.d2g + E5 * b.d2g);
  if (h <= 0.0) {
    out.value = G;
    out.derivative = dG;
  } else {
    const double e = std::exp(-0.5 * h * h);
    out.value = G * e;
    out.derivative = (dG - h * G) * e;
  }
  return out;
}

}  // namespace roughsphere
