#pragma once
// Writes that never leave a half-written file and never overwrite without being asked: the
// content goes to a temporary file beside the target, which is then linked (no overwrite) or
// renamed (overwrite) into place.
#include <filesystem>
#include <functional>
#include <string>

namespace roughsphere::datasets {

enum class Overwrite { refuse, allow };

/// Calls `write(temporary_path)` and moves the result to `path` atomically. With
/// Overwrite::refuse an existing `path` is an error (DataError naming it and suggesting --force),
/// checked before writing and again, atomically, when the file is put in place. On any failure the
/// temporary file is removed and `path` is left as it was. The target's directory must exist.
void write_atomically(const std::filesystem::path& path, Overwrite overwrite,
                      const std::function<void(const std::filesystem::path& temporary)>& write);

/// Writes `text` to `path` with write_atomically (binary, exactly these bytes).
void write_text_file(const std::filesystem::path& path, const std::string& text, Overwrite overwrite);

}  // namespace roughsphere::datasets
