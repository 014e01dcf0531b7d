#include "roughsphere/datasets/portable_random.hpp"

#include <cmath>

namespace roughsphere::datasets {

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a64(std::string_view text) noexcept {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

double portable_log(double x) noexcept {
  // frexp and ldexp are exact; so are the comparisons. Everything else is + - * / on doubles.
  int e = 0;
  double f = std::frexp(x, &e);  // x = f 2^e, f in [0.5, 1)
  constexpr double sqrt_half = 0.70710678118654752440;
  if (f < sqrt_half) {
    f *= 2.0;
    --e;
  }
  // f in [1/sqrt2, sqrt2): s = (f-1)/(f+1) in [-0.172, 0.172), s^2 < 0.0295.
  const double s = (f - 1.0) / (f + 1.0);
  const double s2 = s * s;
  // atanh(s) = s (1 + s^2/3 + s^4/5 + ...); 12 terms leave a remainder below 0.0295^12 / 25.
  double sum = 0.0;
  for (int k = 12; k >= 1; --k) sum = sum * s2 + 1.0 / (2.0 * k + 1.0);
  const double ln_f = 2.0 * s * (1.0 + s2 * sum);
  // ln 2 split in two so that e * ln2_hi is exact for |e| < 2^11 (ln2_hi has 32 significant bits).
  constexpr double ln2_hi = 0.693147180369123816490;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  return static_cast<double>(e) * ln2_hi + (static_cast<double>(e) * ln2_lo + ln_f);
}

double PortableNormal::uniform() {
  return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
}

double PortableNormal::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * portable_log(s) / s);  // sqrt is exactly rounded (IEEE)
  spare_ = v * factor;
  has_spare_ = true;
  return u * factor;
}

}  // namespace roughsphere::datasets
