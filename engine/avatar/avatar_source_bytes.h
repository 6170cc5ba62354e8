#pragma once
// An avatar file as it was read, before parsing: what the exporter edits (avatar_export.h) and
// what avatar_source.h finds for a preset name or a path.
#include <filesystem>
#include <string>

namespace fa {

// An avatar file's bytes and how to read them (avatar_gltf.h's parseAvatar).
struct AvatarSourceBytes {
    std::string bytes;
    std::string name;               // for messages: the path, or "SA_male (preset)"
    std::filesystem::path baseDir;  // a .gltf's external files are read from here; empty: none
    bool binary = true;             // .glb or .vrm; false: .gltf JSON
};

}  // namespace fa
