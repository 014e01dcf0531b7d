#pragma once
// Every input file is read through here: opened without blocking (a FIFO with no writer does not
// hang the reader), refused unless it is a regular file (a directory, FIFO, device or socket is
// named as what it is), refused when larger than the file-size limit (checked with fstat before
// any byte is read, and the read itself is bounded, so /dev/zero or a growing file cannot
// exhaust memory).
#include <cstdint>
#include <filesystem>
#include <string>

namespace roughsphere::datasets {

/// The whole file as bytes. Throws DataError(path, 0, ...) when it is missing, not a regular file,
/// unreadable, or larger than the file-size limit (roughsphere/model/input_limits.hpp, the CLI's
/// --max-file-size; the message names it).
std::string read_input_file(const std::filesystem::path& path);

}  // namespace roughsphere::datasets
