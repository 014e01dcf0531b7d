#pragma once
// Random numbers that are the same bit for bit on every conforming platform: std::mt19937_64's
// output sequence is fixed by the C++ standard, but the std:: distributions are not (libstdc++,
// libc++ and MSVC give different normal deviates for the same engine). The conversions here use
// only IEEE-754 operations that are exactly rounded (+, -, *, /, sqrt) and a natural logarithm
// written in those operations, so the results depend on nothing but the seed.
#include <cstdint>
#include <random>
#include <string_view>

namespace roughsphere::datasets {

/// SplitMix64 (Steele, Lea & Flood 2014): a bijective 64-bit mixer, used to derive seeds.
std::uint64_t splitmix64(std::uint64_t x) noexcept;

/// FNV-1a 64-bit hash of a string (for per-set seeds derived from set names).
std::uint64_t fnv1a64(std::string_view text) noexcept;

/// Natural logarithm of a finite x > 0 from exactly rounded operations only: x = f 2^e with
/// f in [1/sqrt2, sqrt2), ln f = 2 atanh((f-1)/(f+1)) by its series. Within a few ulp of std::log,
/// and identical on every IEEE-754 platform (compiled without floating-point contraction).
double portable_log(double x) noexcept;

/// Standard normal deviates N(0, 1) by Marsaglia's polar method on a std::mt19937_64.
class PortableNormal {
 public:
  explicit PortableNormal(std::uint64_t seed) : engine_(seed) {}

  /// Uniform on [0, 1) with 53 random bits: (x >> 11) 2^-53.
  double uniform();
  /// One N(0, 1) deviate. Deviates come in pairs; the second of each pair is kept for the next call.
  double operator()();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace roughsphere::datasets
