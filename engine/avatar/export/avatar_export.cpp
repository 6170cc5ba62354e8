// avatar_export.h: the source document's JSON edited with nlohmann (so that what tinygltf does
// not model is carried too), its buffers merged into one, the joints moved, the meshes baked
// (avatar_export_bake.cpp), the VRM parts scaled (avatar_export_vrm.cpp), written as GLB.
#include "avatar_export.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "avatar_export_detail.h"
#include "skinning.h"

namespace fa {
using namespace export_detail;
using namespace gltf_detail;

const char* avatarFormatName(AvatarFormat format) {
    switch (format) {
        case AvatarFormat::Vrm0: return "VRM 0.x";
        case AvatarFormat::Vrm1: return "VRM 1.0";
        default: return "glTF";
    }
}

const char* avatarFormatExtension(AvatarFormat format) { return format == AvatarFormat::Gltf ? ".glb" : ".vrm"; }

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67, kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;

std::uint32_t u32At(const std::string& bytes, size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// The source's JSON: a .gltf's whole text, or a GLB's first chunk.
Json sourceJson(const AvatarSourceBytes& source) {
    std::string text = source.bytes;
    if (source.binary) {
        if (source.bytes.size() < 20 || u32At(source.bytes, 0) != kGlbMagic || u32At(source.bytes, 16) != kJsonChunk ||
            u32At(source.bytes, 12) > source.bytes.size() - 20)
            fail(source.name, "not a glTF binary file (no GLB header and JSON chunk)");
        text = source.bytes.substr(20, u32At(source.bytes, 12));
    }
    Json gltf = Json::parse(text, nullptr, false);
    if (gltf.is_discarded() || !gltf.is_object()) fail(source.name, "its glTF JSON does not parse");
    return gltf;
}

void append(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

std::string glbOf(const Json& gltf, std::string bin) {
    std::string json = gltf.dump(-1, ' ', false, Json::error_handler_t::replace);
    while (json.size() % 4) json.push_back(' ');
    while (bin.size() % 4) bin.push_back('\0');
    std::string out;
    append(out, kGlbMagic);
    append(out, 2);
    append(out, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    append(out, static_cast<std::uint32_t>(json.size()));
    append(out, kJsonChunk);
    out += json;
    if (!bin.empty()) {
        append(out, static_cast<std::uint32_t>(bin.size()));
        append(out, kBinChunk);
        out += bin;
    }
    return out;
}

// Every buffer of the source into the one the GLB carries, views re-pointed; images that were
// files or data: URIs into views of their own, their bytes unchanged.
void mergeBuffers(const tinygltf::Model& model, const std::string& source, Json& gltf, BinBuilder& bin) {
    std::vector<size_t> base;
    for (const tinygltf::Buffer& b : model.buffers) {
        while (bin.bin.size() % 4) bin.bin.push_back('\0');
        base.push_back(bin.bin.size());
        bin.bin.append(reinterpret_cast<const char*>(b.data.data()), b.data.size());
    }
    if (gltf.contains("bufferViews"))
        for (Json& view : gltf["bufferViews"]) {
            const size_t buffer = view.value("buffer", 0u);
            if (buffer >= base.size()) fail(source, "a buffer view names buffer " + std::to_string(buffer) + ", which does not exist");
            view["buffer"] = 0;
            view["byteOffset"] = view.value("byteOffset", size_t(0)) + base[buffer];
        }
    if (!gltf.contains("images")) return;
    for (size_t i = 0; i < model.images.size() && i < gltf["images"].size(); ++i) {
        Json& image = gltf["images"][i];
        if (!image.contains("uri")) continue;
        const std::vector<unsigned char>& bytes = model.images[i].image;
        if (bytes.empty()) fail(source, "image " + std::to_string(i) + ": its file could not be read to embed it");
        std::string mime = image.value("mimeType", std::string());
        if (mime.empty() && bytes.size() >= 4 && std::memcmp(bytes.data(), "\x89PNG", 4) == 0) mime = "image/png";
        if (mime.empty() && bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) mime = "image/jpeg";
        if (mime.empty()) fail(source, "image " + std::to_string(i) + ": neither PNG nor JPEG and no mimeType: cannot embed it");
        image.erase("uri");
        image["mimeType"] = mime;
        image["bufferView"] = bin.addView(bytes.data(), bytes.size(), 0);
    }
}

// The skeleton's joints that some skin lists: the ones the export moves. The skeleton's other
// joints are only their ancestors (VRoid's and Mixamo's "Armature" root, often with a scale):
// they keep their local transform, so a root stays where it was and importers that take the
// inverse bind matrices in the armature root's space (Blender's) agree with the nodes.
std::vector<bool> movedNodes(const AvatarDocument& doc) {
    std::vector<bool> inSkin(doc.model.nodes.size(), false), moved(doc.model.nodes.size(), false);
    for (const tinygltf::Skin& skin : doc.model.skins)
        for (int j : skin.joints)
            if (j >= 0 && j < static_cast<int>(inSkin.size())) inSkin[j] = true;
    for (int n : doc.nodeOfJoint) moved[n] = inSkin[n];
    return moved;
}

// Each node's world matrix once the moved joints stand where the fitted skeleton has them (file
// space); they keep their world rotation and scale, other nodes their local transform.
std::vector<glm::dmat4> fittedWorld(const AvatarDocument& doc, const std::vector<glm::dmat4>& fittedModel,
                                    const std::vector<bool>& moved) {
    const size_t count = doc.model.nodes.size();
    std::vector<int> jointOfNode(count, -1);
    for (size_t j = 0; j < doc.nodeOfJoint.size(); ++j)
        if (moved[doc.nodeOfJoint[j]]) jointOfNode[doc.nodeOfJoint[j]] = static_cast<int>(j);
    const glm::dmat4 toFile = glm::inverse(doc.toModel);
    std::vector<glm::dmat4> world(count);
    std::vector<bool> done(count, false);
    // Parents first: each node after the chain above it (the graph is checked acyclic).
    for (size_t start = 0; start < count; ++start) {
        std::vector<int> chain;
        for (int n = static_cast<int>(start); n >= 0 && !done[n]; n = doc.graph.parent[n]) chain.push_back(n);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const int n = *it, parent = doc.graph.parent[n];
            const glm::dmat4& was = doc.graph.global[n];
            if (jointOfNode[n] >= 0) {
                world[n] = was;
                world[n][3] = toFile * fittedModel[jointOfNode[n]][3];
            } else if (parent >= 0) {
                world[n] = world[parent] * glm::inverse(doc.graph.global[parent]) * was;
            } else {
                world[n] = was;
            }
            done[n] = true;
        }
    }
    return world;
}

void checkSameSkeleton(const Skeleton& avatar, const Skeleton& fitted) {
    bool same = avatar.joints.size() == fitted.joints.size() && avatar.bone == fitted.bone;
    for (size_t j = 0; same && j < avatar.joints.size(); ++j)
        same = avatar.joints[j].name == fitted.joints[j].name && avatar.joints[j].parent == fitted.joints[j].parent;
    if (!same) throw std::invalid_argument("exportFittedAvatar: the fitted skeleton was not made from this avatar");
}

void putExtras(Json& gltf, Json extras, const std::string& source) {
    Json* holder = &gltf["asset"];
    if (gltf.contains("scenes") && gltf["scenes"].is_array() && !gltf["scenes"].empty()) {
        const size_t scene = gltf.value("scene", size_t(0));
        if (scene >= gltf["scenes"].size()) fail(source, "the default scene " + std::to_string(scene) + " does not exist");
        holder = &gltf["scenes"][scene];
    }
    Json& slot = (*holder)["extras"];
    if (slot.is_null()) slot = Json::object();
    if (!slot.is_object()) fail(source, "its extras are not an object: nowhere to put extras.fittedAvatars");
    slot["fittedAvatars"] = std::move(extras);
}

}  // namespace

AvatarFormat checkExportable(const AvatarSourceBytes& source) {
    const Json gltf = sourceJson(source);
    const AvatarFormat format = formatOf(gltf);
    checkLicence(gltf, format, source.name);
    return format;
}

namespace {

// The moved joints' nodes given their new local translations; returns how many.
size_t moveJointNodes(const AvatarDocument& doc, const std::vector<bool>& moved, const std::vector<glm::dmat4>& world,
                      Json& gltf) {
    size_t count = 0;
    for (int node : doc.nodeOfJoint) {
        if (!moved[node]) continue;
        const int parent = doc.graph.parent[node];
        const glm::dvec3 local = parent >= 0 ? glm::dvec3(glm::inverse(world[parent]) * world[node][3]) : glm::dvec3(world[node][3]);
        Json& n = gltf["nodes"][node];
        if (n.contains("matrix")) {
            for (int c = 0; c < 3; ++c) n["matrix"][12 + c] = local[c];
        } else {
            n["translation"] = {local.x, local.y, local.z};
        }
        ++count;
    }
    return count;
}

// Each skin's inverse bind matrices from its joints' new world matrices (the last row exactly
// 0 0 0 1, as glTF's validator wants of an affine matrix).
void writeInverseBinds(const AvatarDocument& doc, const std::set<int>& skins, const std::vector<glm::dmat4>& world,
                       Json& gltf, BinBuilder& bin) {
    for (int s : skins) {
        std::vector<float> matrices;
        for (int joint : doc.model.skins[s].joints) {
            const glm::dmat4 inverse = glm::inverse(world[joint]);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) matrices.push_back(static_cast<float>(r == 3 ? (c == 3 ? 1.0 : 0.0) : inverse[c][r]));
        }
        gltf["skins"][s]["inverseBindMatrices"] = bin.addFloatAccessor(matrices, 16, false, 0);
    }
}

// The caller's extras with each humanoid bone's node and where it stands in the fitted rest
// pose, scene space: what another engine (and tests/blender_check.py) can check the nodes against.
Json extrasWithJoints(const std::string& extrasJson, const Skeleton& skeleton, const AvatarDocument& doc,
                      const std::vector<glm::dmat4>& world) {
    Json extras = Json::parse(extrasJson, nullptr, false);
    if (extras.is_discarded() || !extras.is_object())
        throw std::invalid_argument("exportFittedAvatar: the extras are not a JSON object");
    Json& nodes = extras["humanoid_nodes"] = Json::object();
    Json& at = extras["joints"] = Json::object();
    for (int b = 0; b < kHumanBoneCount; ++b) {
        if (skeleton.bone[b] < 0) continue;
        const int node = doc.nodeOfJoint[skeleton.bone[b]];
        const char* name = humanBoneName(static_cast<HumanBone>(b));
        nodes[name] = node;
        at[name] = {world[node][3].x, world[node][3].y, world[node][3].z};
    }
    return extras;
}

}  // namespace

ExportedAvatar exportFittedAvatar(const AvatarSourceBytes& source, const FittedSkeleton& fitted,
                                  const std::string& extrasJson) {
    ExportedAvatar out;
    out.format = checkExportable(source);
    AvatarDocument doc;
    const Avatar avatar = parseAvatarDocument(source.bytes, source.name, source.baseDir, source.binary, &doc);
    checkSameSkeleton(avatar.skeleton, fitted.skeleton);
    Json gltf = sourceJson(source);
    BinBuilder bin(gltf);
    mergeBuffers(doc.model, source.name, gltf, bin);

    const std::vector<glm::dmat4> fittedModel = modelTransforms(fitted.skeleton);
    const std::vector<bool> moved = movedNodes(doc);
    const std::vector<glm::dmat4> world = fittedWorld(doc, fittedModel, moved);
    out.movedJoints = moveJointNodes(doc, moved, world, gltf);

    // The skins the scene's meshes use are the ones baked and given new inverse binds.
    std::set<int> skins;
    for (int node : sceneNodes(doc.model, doc.graph, source.name))
        if (doc.model.nodes[node].mesh >= 0 && doc.model.nodes[node].skin >= 0) skins.insert(doc.model.nodes[node].skin);
    writeInverseBinds(doc, skins, world, gltf, bin);

    // The fitted palette (skinning.h, model space) seen from file space.
    const std::vector<glm::dmat4> palette = skinningPalette(fittedModel, fitted, avatar.inverseBind);
    std::vector<glm::dmat4> filePalette;
    const glm::dmat4 toFile = glm::inverse(doc.toModel);
    for (const glm::dmat4& p : palette) filePalette.push_back(toFile * p * doc.toModel);
    bakeSkinnedMeshes(doc, filePalette, skins, source.name, gltf, bin, out);

    scaleVrmLengths(gltf, out.format, fitted.uniformScale);
    putExtras(gltf, extrasWithJoints(extrasJson, avatar.skeleton, doc, world), source.name);
    while (bin.bin.size() % 4) bin.bin.push_back('\0');
    gltf["buffers"] = Json::array({Json{{"byteLength", bin.bin.size()}}});
    out.glb = glbOf(gltf, std::move(bin.bin));
    return out;
}

}  // namespace fa
