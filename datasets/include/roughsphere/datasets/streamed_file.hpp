#pragma once
// A (temporary) file written in pieces with write(2), every call checked, and close(2) checked:
// ENOSPC, EDQUOT, EFBIG and EIO become a DataError naming the target the user asked for. Used
// inside write_atomically (atomic_file.hpp) by writers that stream (solve --batch).
#include <filesystem>
#include <string>
#include <string_view>

namespace roughsphere::datasets {

class StreamedFile {
 public:
  /// Creates or truncates `file` (not following a symbolic link); `target` names it in errors.
  StreamedFile(const std::filesystem::path& file, std::string target);
  ~StreamedFile();  ///< closes a file not closed yet (the caller's error path: it is removed anyway)
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  void write(std::string_view bytes);
  void close();

 private:
  int fd_ = -1;
  std::string target_;
};

}  // namespace roughsphere::datasets
