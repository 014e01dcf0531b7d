#include "roughsphere/model/normal_moments.hpp"

#include <cmath>
#include <vector>

#include "roughsphere/model/constants.hpp"
#include "roughsphere/model/tanh_sinh.hpp"

namespace roughsphere {

double scaled_normal_moment_quadrature(double n, double h) {
  // The integrand peaks at t = max(0, -h); beyond t = peak + 14 it is below e^{-98} of its peak.
  const double peak = h < 0.0 ? -h : 0.0;
  const double split = peak > 1.0 ? peak : 1.0;
  const double end = peak + 14.0;
  // exp(-t h - t^2/2) relative to the peak value exp(h^2/2) for h < 0 is exp(-(t + h)^2 / 2):
  // written that way it never overflows; the factor exp(h^2/2) is put back at the end.
  const double shift = h < 0.0 ? 0.5 * h * h : 0.0;
  auto f = [&](double t, double from_a, double) {
    const double tt = t == 0.0 ? from_a : t;
    return std::pow(tt, n) * std::exp(-tt * h - 0.5 * tt * tt - shift);
  };
  double sum = integrate_tanh_sinh(f, 0.0, split, 1e-14, 12).value;
  sum += integrate_tanh_sinh(
             [&](double t, double, double) {
               return std::pow(t, n) * std::exp(-t * h - 0.5 * t * t - shift);
             },
             split, end, 1e-14, 12)
             .value;
  return sum * std::exp(shift) / std::sqrt(2.0 * pi);
}

namespace {

constexpr double table_lo = -8.0, table_hi = 37.0, table_step = 1.0 / 32.0;

struct Table {
  // G = F_{3/2} s(h) with its first two derivatives, s = e^{h^2/2} for h > 0 (G then decays only
  // algebraically, so the table keeps its relative accuracy in the tail) and s = 1 for h <= 0
  // (where F itself grows only like |h|^1.5). h = 0 is a node, so each cell holds a smooth
  // function. Derivatives from dF_n/dh = -n F_{n-1} and F_{-1/2} = 2 (F_{3/2} + h F_{1/2}):
  // F' = -1.5 F_{1/2}, F'' = 1.5 (F_{3/2} + h F_{1/2}).
  std::vector<double> g, dg, d2g;
  Table() {
    const int n = static_cast<int>(std::lround((table_hi - table_lo) / table_step)) + 1;
    g.resize(n);
    dg.resize(n);
    d2g.resize(n);
    for (int i = 0; i < n; ++i) {
      const double h = table_lo + i * table_step;
      const double unscale = h > 0.0 ? 1.0 : std::exp(-0.5 * h * h);
      const double F = scaled_normal_moment_quadrature(1.5, h) * unscale;   // times s(h)
      const double F12 = scaled_normal_moment_quadrature(0.5, h) * unscale;
      const double d1 = -1.5 * F12, d2 = 1.5 * (F + h * F12);
      g[i] = F;
      if (h > 0.0) {  // (F s)' = (F' + h F) s, (F s)'' = (F'' + 2 h F' + (1 + h^2) F) s
        dg[i] = d1 + h * F;
        d2g[i] = d2 + 2.0 * h * d1 + (1.0 + h * h) * F;
      } else {
        dg[i] = d1;
        d2g[i] = d2;
      }
    }
  }
};

const Table& table() {
  static const Table t;  // thread-safe initialisation (C++11 magic static)
  return t;
}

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
  const Table& t = table();
  const double u = (h - table_lo) / table_step;
  int i = static_cast<int>(u);
  if (i >= static_cast<int>(t.g.size()) - 1) i = static_cast<int>(t.g.size()) - 2;
  const double s = u - i, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite on the cell [i, i+1] from G, G', G'' at both ends (error ~ step^6).
  const double D = table_step, D2 = D * D;
  const double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, H1 = s - 6 * s3 + 8 * s4 - 3 * s5;
  const double H2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5), H3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double H4 = -4 * s3 + 7 * s4 - 3 * s5, H5 = 0.5 * (s3 - 2 * s4 + s5);
  const double E0 = -30 * s2 + 60 * s3 - 30 * s4, E1 = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  const double E2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4), E3 = -E0;
  const double E4 = -12 * s2 + 28 * s3 - 15 * s4, E5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  const double G = H0 * t.g[i] + H1 * D * t.dg[i] + H2 * D2 * t.d2g[i] + H3 * t.g[i + 1] +
                   H4 * D * t.dg[i + 1] + H5 * D2 * t.d2g[i + 1];
  const double dG = (E0 * t.g[i] + E3 * t.g[i + 1]) / D + E1 * t.dg[i] + E4 * t.dg[i + 1] +
                    D * (E2 * t.d2g[i] + E5 * t.d2g[i + 1]);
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
