#pragma once
// Every solve returns a status beside its numbers; a result is usable only when converged.
#include <string>
#include <string_view>

namespace roughsphere {

enum class Status {
  converged,         ///< the result is valid to the requested accuracy
  not_converged,     ///< the iteration stopped before meeting its tolerance
  outside_validity,  ///< the inputs lie outside the range where the model holds
};

constexpr std::string_view to_string(Status s) noexcept {
  switch (s) {
    case Status::converged: return "converged";
    case Status::not_converged: return "not_converged";
    case Status::outside_validity: return "outside_validity";
  }
  return "unknown";
}

/// Status with a human-readable reason; the common part of every result.
struct SolveReport {
  Status status = Status::converged;
  std::string message;  ///< empty when converged without remark
  bool usable() const noexcept { return status == Status::converged; }
};

}  // namespace roughsphere
