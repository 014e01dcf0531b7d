#pragma once
// For fuzz_hdf5 under AddressSanitizer: the library reads each file in a forked child whose
// stderr is /dev/null, so a sanitizer report there would vanish (the child just fails, and the
// reader throws DataError "the reader process failed"). Instead, each child writes its report to
// a file of its own (installed by a fork handler), and libFuzzer's death callback, which would
// dump the input as a crash from the child, is removed there. After each read the harness
// triages the reports:
// - a memory error first seen inside the HDF5 C library (the first frame that is not the
//   sanitizer's own interceptor is in libhdf5*): HDF5's bug on a corrupt file, uninstrumented and
//   not ours to fix, and contained by design (the child dies, the caller gets a DataError);
// - anything else (a frame of this project's code, any UndefinedBehaviorSanitizer report): a
//   finding. The report is printed and the harness aborts, so libFuzzer records the input.
// Without AddressSanitizer (the replay tests) this does nothing.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROUGHSPHERE_FUZZ_HAS_ASAN 1
#endif
#endif

#ifdef ROUGHSPHERE_FUZZ_HAS_ASAN
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>
#endif

#include "fuzz_input_file.hpp"

namespace roughsphere::fuzz {

namespace detail {
inline const std::filesystem::path& child_report_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = process_dir() / "child-reports";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// The function a stack frame names: "    #1 0x7f.. in H5HG_read (/lib/...)" -> "H5HG_read"; ""
// when the frame has none.
inline std::string frame_function(const std::string& frame) {
  const auto in = frame.find(" in ");
  if (in == std::string::npos) return {};
  const auto start = in + 4;
  return frame.substr(start, frame.find(" (", start) - start);
}

// The sanitizer runtime's own frames: its interceptors of the C library and of new/delete.
inline bool runtime_frame(const std::string& function) {
  for (const char* prefix : {"__asan", "__interceptor", "___interceptor", "__sanitizer", "__ubsan"})
    if (function.rfind(prefix, 0) == 0) return true;
  for (const char* name : {"malloc", "calloc", "realloc", "free", "memcpy", "memmove", "memset",
                           "memcmp", "strlen", "strnlen", "strcpy", "strncpy", "strcmp", "strncmp",
                           "strdup", "strcat", "strchr", "strrchr"})
    if (function == name) return true;
  return function.rfind("operator new", 0) == 0 || function.rfind("operator delete", 0) == 0;
}

// True when the report's first frame outside the sanitizer runtime lies in the HDF5 library.
inline bool first_frame_in_hdf5(const std::string& report) {
  std::istringstream lines(report);
  std::string line;
  while (std::getline(lines, line)) {
    const auto hash = line.find_first_not_of(' ');
    if (hash == std::string::npos || line[hash] != '#') continue;  // not a stack frame
    if (runtime_frame(frame_function(line))) continue;
    return line.find("/libhdf5") != std::string::npos;
  }
  return false;
}
}  // namespace detail

/// Installs the fork handler once (before the first read).
inline void route_child_sanitizer_reports() {
#ifdef ROUGHSPHERE_FUZZ_HAS_ASAN
  static const bool installed = [] {
    static const std::string prefix = (detail::child_report_dir() / "report").string();
    ::pthread_atfork(nullptr, nullptr, [] {
      __sanitizer_set_death_callback(nullptr);
      __sanitizer_set_report_path(prefix.c_str());  // report.<pid>
    });
    return true;
  }();
  (void)installed;
#endif
}

/// Triages and removes the reports the children wrote since the last call (see above).
inline void triage_child_sanitizer_reports() {
#ifdef ROUGHSPHERE_FUZZ_HAS_ASAN
  for (const auto& entry : std::filesystem::directory_iterator(detail::child_report_dir())) {
    std::ifstream in(entry.path());
    const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::filesystem::remove(entry.path());
    const bool asan = report.find("ERROR: AddressSanitizer") != std::string::npos;
    if (asan && detail::first_frame_in_hdf5(report)) continue;  // HDF5's own, contained
    std::fprintf(stderr, "roughsphere fuzz: sanitizer report from the reader's child process:\n%s\n",
                 report.c_str());
    require(false, "no sanitizer report in the reader's child process outside the HDF5 library");
  }
#endif
}

}  // namespace roughsphere::fuzz
