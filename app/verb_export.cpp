// `fitted-avatars export PROFILE.json [--avatar NAME|FILE] [--method fitted|uniform]
//  --out FITTED.glb|FITTED.vrm`: the avatar with step 3's fitted skeleton as its rest pose, as a
// file other programs load (engine/avatar/export/avatar_export.h). Not in cli.md; the project adds it as it
// adds `adjust` and `study`.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "arguments.h"
#include "atomic_file.h"
#include "avatar_export.h"
#include "avatar_gltf.h"
#include "avatar_source.h"
#include "profile_io.h"
#include "usage_error.h"
#include "verbs.h"
#include "walkin_offsets.h"

namespace fa {

static constexpr const char* kExportHelp = R"(usage: fitted-avatars export PROFILE.json [--avatar NAME|FILE] [--method fitted|uniform] --out FITTED.glb|FITTED.vrm

Writes the avatar with step 3's fitted skeleton as its rest pose, for Unity, Unreal, Godot,
Blender or a VTuber application (app/README.md, "Use it in your engine"). The source file's own
document is edited: joint nodes moved, skinned meshes (and their morph targets) baked, inverse
bind matrices recomputed; materials, textures, VRM meta, expressions, spring bones and other
extensions are carried over. The profile's measurements, step 3's chains and step 4's
device-to-joint offsets go in the default scene's extras.fittedAvatars.
--avatar   a preset or a .glb, .gltf or .vrm file; default the avatar of the profile's offsets,
           else SA_male
--method   fitted (default): step 3's chains; uniform: the eye-height scale only
--out      .vrm for a VRM source (VRM 0.x stays 0.x, 1.0 stays 1.0), .glb for any other; written
           atomically. A VRM whose licence prohibits modification is refused.
)";

namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

int runExport(const VerbArgs& argv) {
    const Arguments args(argv, {"--avatar", "--method", "--out"}, {});
    if (args.help()) {
        std::fputs(kExportHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one PROFILE.json");
    ScalingMethod method = ScalingMethod::Fitted;
    if (auto m = args.value("--method")) {
        if (*m == "uniform") method = ScalingMethod::Uniform;
        else if (*m != "fitted") throw UsageError("--method '" + *m + "' is not fitted or uniform");
    }
    const std::string out = args.required("--out");
    const std::string ext = lowerExtension(out);
    if (ext != ".glb" && ext != ".vrm") throw UsageError("--out '" + out + "' is neither a .glb nor a .vrm file");
    const std::string profilePath = args.positionals()[0];
    const Profile profile = readProfile(profilePath);
    const std::string avatarName =
        args.value("--avatar").value_or(profile.offsets ? profile.offsets->avatar : std::string(kDefaultAvatar));

    const AvatarSourceBytes source = resolveAvatarSource(avatarName);
    const AvatarFormat format = checkExportable(source);
    if (ext != avatarFormatExtension(format))
        throw UsageError("--out '" + out + "': " + avatarName + " is " + avatarFormatName(format) + ", written as " +
                         avatarFormatExtension(format) + " (VRM sources as .vrm, other glTF as .glb)");
    const Avatar avatar = parseAvatar(source.bytes, source.name, source.baseDir, source.binary);
    const FittedSkeleton fitted = fitSkeleton(avatar.skeleton, profile, method);
    std::optional<TrackerOffsets> offsets;
    std::string walkin;
    if (profile.walkin) {
        const WalkinMode mode = profile.tpose ? WalkinMode::Measured : WalkinMode::Paper;
        offsets = computeWalkinOffsets(profile, fitted, avatarName, method, mode).offsets;
        walkin = walkinModeName(mode);
    }
    const std::string extras =
        exportExtrasJson(profile, fitted, avatarName, method, offsets ? &*offsets : nullptr, walkin);
    const ExportedAvatar exported = exportFittedAvatar(source, fitted, extras);
    writeFileAtomically(out, exported.glb);
    std::printf("export: %s (%s, %s): %zu joints moved, %zu vertices and %zu morph targets baked, uniform scale %.4f%s, "
                "written to %s\n",
                avatarName.c_str(), scalingMethodName(method), avatarFormatName(exported.format), exported.movedJoints,
                exported.bakedVertices, exported.bakedMorphTargets, fitted.uniformScale,
                offsets ? "" : "; the profile has no walk-in, so no device offsets", out.c_str());
    return 0;
}

}  // namespace fa
