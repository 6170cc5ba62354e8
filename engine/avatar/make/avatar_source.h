#pragma once
// cli.md's `NAME|FILE`: a preset name (made procedurally, no file needed) or a path to a .glb,
// .gltf or .vrm file.
#include <string>

#include "avatar.h"
#include "avatar_source_bytes.h"

namespace fa {

// The avatar a verb uses when --avatar is not given: the paper's standard avatar.
constexpr const char* kDefaultAvatar = "SA_male";

// Throws InputError naming the argument when it is neither a preset nor a readable avatar.
Avatar resolveAvatar(const std::string& nameOrFile);

// Only the skeleton, without building a mesh: what calibration needs.
Skeleton resolveAvatarSkeleton(const std::string& nameOrFile);

// The avatar's file as bytes, for the exporter (engine/avatar/export/avatar_export.h): a preset's .glb as the build
// made it (made anew where there is none), or the file. InputError as resolveAvatar.
AvatarSourceBytes resolveAvatarSource(const std::string& nameOrFile);

}  // namespace fa
