#include "avatar_source.h"

#include <filesystem>
#include <optional>
#include <system_error>

#include "atomic_file.h"
#include "avatar_gltf.h"
#include "glb_writer.h"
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

// The preset's .glb as the build made it (app/CMakeLists.txt: make-avatar into
// BUILD/assets/avatars), beside the running program's folder (BUILD/app or BUILD/tests): loading
// it is several times faster than making the preset's mesh again, most of all under the
// sanitizers. Only one at least as new as the fitted-avatars beside it, which the build makes
// the presets with and relinks whenever the procedural code changes; anywhere else (an
// installed program, a build that has not made them yet) the preset is made anew.
std::optional<std::filesystem::path> builtPreset(const std::string& name) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return std::nullopt;
    const fs::path build = exe.parent_path().parent_path();
    const fs::path file = build / "assets" / "avatars" / (name + ".glb"), maker = build / "app" / "fitted-avatars";
    const auto made = fs::last_write_time(file, ec);
    if (ec) return std::nullopt;
    const auto linked = fs::last_write_time(maker, ec);
    if (ec || made < linked) return std::nullopt;
    return file;
}

}  // namespace

Avatar resolveAvatar(const std::string& nameOrFile) {
    if (auto preset = presetProportions(nameOrFile)) {
        if (const auto file = builtPreset(nameOrFile)) {
            Avatar a = loadAvatar(file->string());
            // The skeleton exactly as make-avatar makes it (the file's floats keep it to about
            // 5e-9 m), so that a preset's numbers do not depend on where it came from.
            Skeleton exact = makeProceduralSkeleton(*preset, nameOrFile);
            bool same = exact.joints.size() == a.skeleton.joints.size() && exact.bone == a.skeleton.bone;
            for (size_t j = 0; same && j < exact.joints.size(); ++j)
                same = exact.joints[j].name == a.skeleton.joints[j].name && exact.joints[j].parent == a.skeleton.joints[j].parent;
            if (same) {
                a.skeleton = std::move(exact);
                a.inverseBind.clear();
                for (const glm::dmat4& m : modelTransforms(a.skeleton)) a.inverseBind.push_back(glm::inverse(m));
                a.name = nameOrFile;
                return a;
            }
        }
        return makeProceduralAvatar(*preset, nameOrFile);
    }
    checkFile(nameOrFile);
    return loadAvatar(nameOrFile);
}

AvatarSourceBytes resolveAvatarSource(const std::string& nameOrFile) {
    if (auto preset = presetProportions(nameOrFile)) {
        const std::string name = nameOrFile + " (preset)";
        if (const auto file = builtPreset(nameOrFile)) return {readWholeFile(*file), name, {}, true};
        return {formatGlb(makeProceduralAvatar(*preset, nameOrFile)), name, {}, true};
    }
    checkFile(nameOrFile);
    const std::filesystem::path path(nameOrFile);
    return {readWholeFile(path), nameOrFile, path.parent_path().empty() ? "." : path.parent_path(),
            path.extension() != ".gltf"};
}

Skeleton resolveAvatarSkeleton(const std::string& nameOrFile) {
    if (auto preset = presetProportions(nameOrFile)) return makeProceduralSkeleton(*preset, nameOrFile);
    checkFile(nameOrFile);
    return loadAvatar(nameOrFile).skeleton;
}

}  // namespace fa
