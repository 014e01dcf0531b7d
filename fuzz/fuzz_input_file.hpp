#pragma once
// For harnesses whose library reads a path, not bytes: the fuzz input is written to a file in a
// directory made once per process and removed at normal exit (a crash leaves it behind). The
// directory is made under $ROUGHSPHERE_FUZZ_TMPDIR when set (scripts/fuzz.sh points it into its
// work directory), else under /dev/shm when it exists (no disk I/O per input), else under the
// system's temporary directory.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace roughsphere::fuzz {

namespace detail {
inline std::filesystem::path make_process_dir() {
  std::error_code ec;
  std::filesystem::path base = std::filesystem::temp_directory_path();
  if (const char* chosen = std::getenv("ROUGHSPHERE_FUZZ_TMPDIR"); chosen && *chosen)
    base = chosen;
  else if (std::filesystem::is_directory("/dev/shm", ec))
    base = "/dev/shm";
  std::string pattern = (base / "roughsphere-fuzz-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    std::perror("roughsphere fuzz: mkdtemp");
    std::abort();
  }
  return pattern;
}

struct ProcessDir {
  std::filesystem::path path = make_process_dir();
  ~ProcessDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};
}  // namespace detail

/// The per-process directory (created on first use).
inline const std::filesystem::path& process_dir() {
  static const detail::ProcessDir dir;
  return dir.path;
}

/// Writes `size` bytes to `name` in the per-process directory (replacing it) and returns its path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data,
                                         std::size_t size) {
  const std::filesystem::path path = process_dir() / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror("roughsphere fuzz: fopen");
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size) {
    std::perror("roughsphere fuzz: fwrite");
    std::abort();
  }
  if (std::fclose(f) != 0) {
    std::perror("roughsphere fuzz: fclose");
    std::abort();
  }
  return path;
}

/// Aborts with a message when a promised property does not hold: libFuzzer records the input as
/// a crash, and the replay test fails.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "roughsphere fuzz: property violated: %s\n", what);
  std::abort();
}

}  // namespace roughsphere::fuzz
