// libFuzzer harness: the unit parser must either return a finite SI value or throw UnitError,
// for any bytes, and never crash or hang.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "roughsphere/units/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using roughsphere::units::Dimension;
  for (Dimension d : {Dimension::length, Dimension::pressure, Dimension::force, Dimension::per_area,
                      Dimension::dimensionless}) {
    try {
      const double v = roughsphere::units::parse_quantity(text, d);
      if (!std::isfinite(v)) std::abort();  // the parser promises finite values
    } catch (const roughsphere::units::UnitError&) {
    }
  }
  return 0;
}
