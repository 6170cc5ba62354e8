#pragma once
// Inside avatar_export: the pieces its three files share (the document and its new buffer, the
// skinning bake, the VRM parts). The conventions are in avatar_export.h.
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "avatar_export.h"
#include "avatar_gltf_detail.h"

namespace fa::export_detail {

using Json = nlohmann::json;

// The output's one buffer: the source's buffers merged, then what the export appends. Each
// appended view starts on a 4-byte boundary, so every accessor in it is aligned.
class BinBuilder {
public:
    explicit BinBuilder(Json& gltf) : gltf_(gltf) {}
    std::string bin;

    // A new buffer view of `bytes`; target 0 for none (inverse bind matrices, images).
    int addView(const void* bytes, size_t size, int target);
    // A new float accessor of count x components values in a view of its own, with min and max
    // where `bounds` (POSITION's must have them).
    int addFloatAccessor(const std::vector<float>& values, int components, bool bounds, int target);

private:
    Json& gltf_;
};

// The scene's skinned meshes baked from the file's rest pose to the fitted one
// (avatar_export.h). fitPalette: per skeleton joint, the fitted skinning matrix in FILE space
// (taken from the old rest position to the new one); bakedSkins: the skins whose meshes are
// baked. Counts go into `out`.
void bakeSkinnedMeshes(const gltf_detail::AvatarDocument& doc, const std::vector<glm::dmat4>& fitPalette,
                       const std::set<int>& bakedSkins, const std::string& source, Json& gltf, BinBuilder& bin,
                       ExportedAvatar& out);

// The format from the JSON's extensions: VRMC_vrm first, as the loader reads it.
AvatarFormat formatOf(const Json& gltf);
// InputError naming the meta field that prohibits modification (avatar_export.h).
void checkLicence(const Json& gltf, AvatarFormat format, const std::string& source);
// The VRM lengths in bone frames times `scale` (avatar_export.h lists them).
void scaleVrmLengths(Json& gltf, AvatarFormat format, double scale);

}  // namespace fa::export_detail
