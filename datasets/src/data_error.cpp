#include "roughsphere/datasets/data_error.hpp"

namespace roughsphere::datasets {
namespace {
std::string located(const std::string& file, std::size_t line, const std::string& message) {
  if (file.empty()) return message;
  if (line == 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ": " + message;
}
}  // namespace

DataError::DataError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(located(file, line, message)),
      file_(std::move(file)),
      line_(line),
      detail_(message) {}

}  // namespace roughsphere::datasets
