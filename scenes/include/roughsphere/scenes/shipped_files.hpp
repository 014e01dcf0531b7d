#pragma once
// Where the shipped materials table (materials.toml) and envelope data (envelope.json) live: the
// scenes folder of the source tree this library was built from (the defaults of
// `roughsphere scene`). Fixed at configure time in one generated file (shipped_files.cpp.in), so
// no other object depends on where the tree was cloned.
namespace roughsphere::scenes {

/// The source tree's scenes folder, absolute, no trailing slash.
const char* shipped_scenes_dir();

}  // namespace roughsphere::scenes
