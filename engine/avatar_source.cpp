#include "avatar_source.h"

#include <filesystem>

#include "avatar_gltf.h"
#include "error.h"
#include "procedural_avatar.h"

namespace fa {
namespace {

void checkFile(const std::string& nameOrFile) {
    const std::filesystem::path path(nameOrFile);
    const std::string ext = path.extension().string();
    if (ext != ".glb" && ext != ".gltf" && ext != ".vrm") {
        std::string presets;
        for (const std::string& p : presetNames()) presets += (presets.empty() ? "" : ", ") + p;
        throw InputError("avatar '" + nameOrFile + "' is neither a preset (" + presets + ") nor a .glb, .gltf or .vrm file");
    }
}

}  // namespace

Avatar resolveAvatar(const std::string& nameOrFile) {
    if (auto preset = presetProportions(nameOrFile)) return makeProceduralAvatar(*preset, nameOrFile);
    checkFile(nameOrFile);
    return loadAvatar(nameOrFile);
}

Skeleton resolveAvatarSkeleton(const std::string& nameOrFile) {
    if (auto preset = presetProportions(nameOrFile)) return makeProceduralSkeleton(*preset, nameOrFile);
    checkFile(nameOrFile);
    return loadAvatar(nameOrFile).skeleton;
}

}  // namespace fa
