#pragma once
// An error in a scene or materials file, tied to the file, the line and the key it came from:
// "scene.toml:12: contact[1].load: ...". Thrown before any model runs.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace roughsphere::scenes {

class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::size_t line, std::string key, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + key + ": " + message),
        file_(std::move(file)), line_(line), key_(std::move(key)) {}

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }  ///< 1-based; 0 when the file has no line
  const std::string& key() const noexcept { return key_; }  ///< dotted path, e.g. contact[1].load

 private:
  std::string file_;
  std::size_t line_;
  std::string key_;
};

}  // namespace roughsphere::scenes
