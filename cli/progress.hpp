#pragma once
// Progress on stderr, only when stderr is a terminal (never in logs, pipes or CI).
#include <unistd.h>

#include <cstdio>
#include <string>

namespace roughsphere::cli {

inline bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

/// Rewrites one status line in place; finish() ends it.
class ProgressLine {
 public:
  ProgressLine() : enabled_(stderr_is_terminal()) {}
  void show(const std::string& text) const {
    if (enabled_) std::fprintf(stderr, "\r\033[K%s", text.c_str());
  }
  void finish() const {
    if (enabled_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  bool enabled_;
};

}  // namespace roughsphere::cli
