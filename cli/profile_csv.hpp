#pragma once
// Writes the full model's radial profiles as CSV: one header line naming each column and its
// unit, then one line per grid node. Nothing is overwritten without asking: an existing file is
// refused unless `force`, and the data go to a temporary file beside the target that is renamed
// over it only when complete.
#include <string>

#include "roughsphere/model/full_model.hpp"

namespace roughsphere::cli {

/// Throws OptionError("--profile", ...) if `path` exists and !force, or its folder is missing.
void check_profile_target(const std::string& path, bool force);

/// Writes the CSV (temp file + rename). Throws OptionError("--profile", ...) on I/O failure.
void write_profile_csv(const std::string& path, const RadialProfiles& profiles, bool force);

}  // namespace roughsphere::cli
