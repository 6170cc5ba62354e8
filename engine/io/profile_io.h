#pragma once
// The JSON form of a Profile (profile-v1.md). The JSON library stays inside profile_io.cpp.
#include <filesystem>
#include <string>
#include <string_view>

#include "profile.h"

namespace fa {

// Reads a whole profile or throws InputError "<sourceName>: <field path>: <fault>"
// ("p.json: measurements.arm_length_left: not a finite number", "p.json: roles: missing",
// "p.json: not valid JSON: ..."). Unknown keys are ignored. Rotations are [x, y, z, w] and
// are normalised (normalizedFromFile in recording_io.h); a zero one is refused. Beyond
// profile-v1.md it refuses role ids that could not appear in a recording (empty, blanks,
// commas), one device in two roles, and an offsets.method other than fitted or uniform. Its own
// `adjustments` (profile_adjustment.h) it reads strictly: its `measured` body is required and a
// change beyond its bounds is refused naming it ("adjustments.leg_length: ...").
Profile parseProfile(std::string_view json, const std::string& sourceName);

// parseProfile on the file's contents, sourceName = the path; InputError if unreadable.
Profile readProfile(const std::filesystem::path& path);

// Two-space indented JSON, keys in the spec's order; every double reads back bit for bit.
// Optional sections are written only when present. InputError if a name is not UTF-8.
std::string formatProfile(const Profile& profile);

// formatProfile, written atomically (atomic_file.h).
void writeProfile(const std::filesystem::path& path, const Profile& profile);

}  // namespace fa
