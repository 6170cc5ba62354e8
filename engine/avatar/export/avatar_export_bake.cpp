// The skinning bake of avatar_export.h: each skinned primitive's vertices, normals, tangents and
// morph deltas taken from the file's rest pose to the fitted one and appended as new accessors.
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>

#include "avatar_export_detail.h"

namespace fa::export_detail {
using namespace gltf_detail;

int BinBuilder::addView(const void* bytes, size_t size, int target) {
    while (bin.size() % 4) bin.push_back('\0');
    const size_t start = bin.size();
    bin.append(static_cast<const char*>(bytes), size);
    Json view = {{"buffer", 0}, {"byteOffset", start}, {"byteLength", size}};
    if (target) view["target"] = target;
    Json& views = gltf_["bufferViews"];
    if (!views.is_array()) views = Json::array();
    views.push_back(view);
    return static_cast<int>(views.size()) - 1;
}

int BinBuilder::addFloatAccessor(const std::vector<float>& values, int components, bool bounds, int target) {
    static const char* const kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const size_t count = values.size() / components;
    Json a = {{"bufferView", addView(values.data(), values.size() * sizeof(float), target)},
              {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
              {"count", count},
              {"type", components == 16 ? "MAT4" : kTypes[components]}};
    if (bounds && count > 0) {
        std::vector<float> lo(components, std::numeric_limits<float>::infinity()), hi(components, -lo[0]);
        for (size_t i = 0; i < count; ++i)
            for (int c = 0; c < components; ++c) {
                lo[c] = std::min(lo[c], values[i * components + c]);
                hi[c] = std::max(hi[c], values[i * components + c]);
            }
        a["min"] = lo;
        a["max"] = hi;
    }
    Json& accessors = gltf_["accessors"];
    if (!accessors.is_array()) accessors = Json::array();
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
}

namespace {

constexpr int kArrayBuffer = 34962;
const AccessorRule kTangentRule{{TINYGLTF_TYPE_VEC4},
                                {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT}};
const AccessorRule kDeltaRule = kVec3Rule;

int attribute(const std::map<std::string, int>& attributes, const std::string& name) {
    const auto it = attributes.find(name);
    return it == attributes.end() ? -1 : it->second;
}

// A unit direction, or the one given where the map takes it to nothing.
glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double l = glm::length(v);
    return l > 1e-20 ? v / l : fallback;
}

// One skinned mesh node's per-joint matrices, file space: the fitted palette times the file's
// own skinning matrix (joint world times inverse bind), so each vertex goes from where the file
// draws it at rest to where the fitted rest pose puts it.
struct NodeSkinning {
    std::vector<glm::dmat4> toFitted;  // per skin joint
    glm::dmat4 unweighted{1.0};        // a vertex with no weight, as the loader binds it
};

NodeSkinning nodeSkinning(const AvatarDocument& doc, int node, const std::vector<int>& jointOfNode,
                          const std::vector<glm::dmat4>& fitPalette, const std::string& source) {
    const tinygltf::Model& model = doc.model;
    const tinygltf::Skin& skin = model.skins[model.nodes[node].skin];
    std::vector<double> ibm;
    if (skin.inverseBindMatrices >= 0)
        ibm = readAccessor(model, skin.inverseBindMatrices, kMatrixRule,
                           "skin " + std::to_string(model.nodes[node].skin) + " inverse bind matrices", source);
    if (!ibm.empty() && ibm.size() < skin.joints.size() * 16)
        fail(source, "skin " + std::to_string(model.nodes[node].skin) + ": fewer inverse bind matrices than joints");
    NodeSkinning out;
    for (size_t k = 0; k < skin.joints.size(); ++k) {
        glm::dmat4 inverseBind(1.0);
        if (!ibm.empty()) std::memcpy(&inverseBind[0][0], &ibm[16 * k], 16 * sizeof(double));
        const int joint = jointOfNode[skin.joints[k]];
        if (joint < 0)  // the loader's skeleton holds every joint of the scene's skins: a broken invariant
            throw std::logic_error("avatar_export: a skin joint outside the skeleton");
        out.toFitted.push_back(fitPalette[joint] * doc.graph.global[skin.joints[k]] * inverseBind);
    }
    // The loader's rule for a vertex without weights: the mesh node's own transform, then its
    // nearest joint at or above it (else the first joint).
    int joint = 0;
    for (int n = node; n >= 0; n = doc.graph.parent[n])
        if (jointOfNode[n] >= 0) {
            joint = jointOfNode[n];
            break;
        }
    out.unweighted = fitPalette[joint] * doc.graph.global[node];
    return out;
}

// What a primitive's vertices became: the baked accessors, and each vertex's blended linear map
// (for its morph targets).
struct Baked {
    int position = -1, normal = -1, tangent = -1;
    std::vector<glm::dmat3> linear, normalMap;
    std::vector<glm::dvec3> normals, tangents;  // the baked ones, unit
    std::vector<double> sourceNormals, sourceTangents;
};

Baked bake(const tinygltf::Model& model, const tinygltf::Primitive& p, const NodeSkinning& skinning,
           const std::string& what, const std::string& source, BinBuilder& bin) {
    const std::vector<double> pos = readAccessor(model, attribute(p.attributes, "POSITION"), kVec3Rule, what + " POSITION", source);
    const size_t count = pos.size() / 3;
    std::vector<double> weightsSum(count, 0.0);
    std::vector<glm::dmat4> blend(count, glm::dmat4(0.0));
    for (int set = 0; set < 2; ++set) {
        const int j = attribute(p.attributes, "JOINTS_" + std::to_string(set));
        const int w = attribute(p.attributes, "WEIGHTS_" + std::to_string(set));
        if (j < 0 || w < 0) continue;
        const std::vector<double> joints = readAccessor(model, j, kJointsRule, what + " JOINTS", source);
        const std::vector<double> weights = readAccessor(model, w, kWeightsRule, what + " WEIGHTS", source);
        if (joints.size() != 4 * count || weights.size() != 4 * count)
            fail(source, what + ": JOINTS/WEIGHTS count differs from POSITION's");
        for (size_t i = 0; i < 4 * count; ++i) {
            if (!(weights[i] > 0)) continue;
            const size_t joint = static_cast<size_t>(joints[i]);
            if (joint >= skinning.toFitted.size())
                fail(source, what + ": joint index " + std::to_string(joint) + " beyond the skin");
            blend[i / 4] += weights[i] * skinning.toFitted[joint];
            weightsSum[i / 4] += weights[i];
        }
    }
    Baked out;
    std::vector<float> positions(3 * count);
    out.linear.resize(count);
    out.normalMap.resize(count);
    for (size_t v = 0; v < count; ++v) {
        const glm::dmat4 m = weightsSum[v] > 0 ? blend[v] / weightsSum[v] : skinning.unweighted;
        const glm::dvec3 baked(m * glm::dvec4(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0));
        for (int c = 0; c < 3; ++c) positions[3 * v + c] = static_cast<float>(baked[c]);
        out.linear[v] = glm::dmat3(m);
        out.normalMap[v] = glm::transpose(glm::inverse(out.linear[v]));
    }
    out.position = bin.addFloatAccessor(positions, 3, true, kArrayBuffer);

    if (const int n = attribute(p.attributes, "NORMAL"); n >= 0) {
        out.sourceNormals = readAccessor(model, n, kVec3Rule, what + " NORMAL", source);
        if (out.sourceNormals.size() != 3 * count) fail(source, what + ": NORMAL count differs from POSITION's");
        std::vector<float> normals(3 * count);
        for (size_t v = 0; v < count; ++v) {
            const glm::dvec3 was(out.sourceNormals[3 * v], out.sourceNormals[3 * v + 1], out.sourceNormals[3 * v + 2]);
            const glm::dvec3 now = unitOr(out.normalMap[v] * was, unitOr(was, glm::dvec3(0, 1, 0)));
            out.normals.push_back(now);
            for (int c = 0; c < 3; ++c) normals[3 * v + c] = static_cast<float>(now[c]);
        }
        out.normal = bin.addFloatAccessor(normals, 3, false, kArrayBuffer);
    }
    if (const int t = attribute(p.attributes, "TANGENT"); t >= 0) {
        out.sourceTangents = readAccessor(model, t, kTangentRule, what + " TANGENT", source);
        if (out.sourceTangents.size() != 4 * count) fail(source, what + ": TANGENT count differs from POSITION's");
        std::vector<float> tangents(4 * count);
        for (size_t v = 0; v < count; ++v) {
            const double* s = &out.sourceTangents[4 * v];
            const glm::dvec3 was(s[0], s[1], s[2]);
            const glm::dvec3 now = unitOr(out.linear[v] * was, unitOr(was, glm::dvec3(1, 0, 0)));
            out.tangents.push_back(now);
            for (int c = 0; c < 3; ++c) tangents[4 * v + c] = static_cast<float>(now[c]);
            tangents[4 * v + 3] = s[3] < 0 ? -1.0f : 1.0f;
        }
        out.tangent = bin.addFloatAccessor(tangents, 4, false, kArrayBuffer);
    }
    return out;
}

// One morph target's deltas through the vertices' maps (avatar_export.h): attribute name to
// the new accessor.
std::map<std::string, int> bakeTarget(const tinygltf::Model& model, const std::map<std::string, int>& target,
                                      const Baked& baked, const std::string& what, const std::string& source,
                                      BinBuilder& bin) {
    std::map<std::string, int> out;
    const size_t count = baked.linear.size();
    for (const auto& [name, index] : target) {
        if (name != "POSITION" && name != "NORMAL" && name != "TANGENT") continue;  // TEXCOORD, COLOR deltas stay
        const std::vector<double> d = readAccessor(model, index, kDeltaRule, what + " " + name, source);
        if (d.size() != 3 * count) fail(source, what + " " + name + ": count differs from POSITION's");
        std::vector<float> deltas(3 * count);
        for (size_t v = 0; v < count; ++v) {
            const glm::dvec3 delta(d[3 * v], d[3 * v + 1], d[3 * v + 2]);
            glm::dvec3 now;
            if (name == "POSITION") {
                now = baked.linear[v] * delta;
            } else if (name == "NORMAL" && !baked.normals.empty()) {
                const glm::dvec3 was(baked.sourceNormals[3 * v], baked.sourceNormals[3 * v + 1], baked.sourceNormals[3 * v + 2]);
                now = unitOr(baked.normalMap[v] * (was + delta), baked.normals[v]) - baked.normals[v];
            } else if (name == "TANGENT" && !baked.tangents.empty()) {
                const double* s = &baked.sourceTangents[4 * v];
                now = unitOr(baked.linear[v] * (glm::dvec3(s[0], s[1], s[2]) + delta), baked.tangents[v]) - baked.tangents[v];
            } else {
                now = (name == "NORMAL" ? baked.normalMap[v] : baked.linear[v]) * delta;  // no base to add it to
            }
            for (int c = 0; c < 3; ++c) deltas[3 * v + c] = static_cast<float>(now[c]);
        }
        out[name] = bin.addFloatAccessor(deltas, 3, name == "POSITION", kArrayBuffer);
    }
    return out;
}

// What identifies a primitive's vertices: its skin and its vertex accessors (VRoid's primitives
// of one mesh share them).
std::string vertexKey(int skin, const tinygltf::Primitive& p) {
    std::string key = std::to_string(skin);
    for (const char* name : {"POSITION", "NORMAL", "TANGENT", "JOINTS_0", "WEIGHTS_0", "JOINTS_1", "WEIGHTS_1"})
        key.append(1, ',').append(std::to_string(attribute(p.attributes, name)));
    return key;
}

}  // namespace

void bakeSkinnedMeshes(const AvatarDocument& doc, const std::vector<glm::dmat4>& fitPalette,
                       const std::set<int>& bakedSkins, const std::string& source, Json& gltf, BinBuilder& bin,
                       ExportedAvatar& out) {
    const tinygltf::Model& model = doc.model;
    std::vector<int> jointOfNode(model.nodes.size(), -1);
    for (size_t j = 0; j < doc.nodeOfJoint.size(); ++j) jointOfNode[doc.nodeOfJoint[j]] = static_cast<int>(j);
    std::map<std::string, Baked> bakedVertices;
    std::map<std::string, std::map<std::string, int>> bakedTargets;
    std::map<int, int> skinOfMesh;
    for (int node : sceneNodes(model, doc.graph, source)) {
        const tinygltf::Node& n = model.nodes[node];
        if (n.mesh < 0 || n.skin < 0 || !bakedSkins.count(n.skin)) continue;
        if (n.mesh >= static_cast<int>(model.meshes.size()))
            fail(source, describeNode(model, node) + ": mesh " + std::to_string(n.mesh) + " does not exist");
        if (const auto [it, fresh] = skinOfMesh.emplace(n.mesh, n.skin); !fresh) {
            if (it->second != n.skin)
                fail(source, "mesh " + std::to_string(n.mesh) + " is skinned by skins " + std::to_string(it->second) +
                                 " and " + std::to_string(n.skin) + ": one baked rest pose cannot serve both");
            continue;  // the same mesh and skin again: baked already
        }
        const NodeSkinning skinning = nodeSkinning(doc, node, jointOfNode, fitPalette, source);
        const tinygltf::Mesh& mesh = model.meshes[n.mesh];
        for (size_t i = 0; i < mesh.primitives.size(); ++i) {
            const tinygltf::Primitive& p = mesh.primitives[i];
            if (attribute(p.attributes, "POSITION") < 0) continue;
            const std::string what = "mesh " + std::to_string(n.mesh) + " primitive " + std::to_string(i);
            const std::string key = vertexKey(n.skin, p);
            auto it = bakedVertices.find(key);
            if (it == bakedVertices.end()) {
                it = bakedVertices.emplace(key, bake(model, p, skinning, what, source, bin)).first;
                out.bakedVertices += it->second.linear.size();
            }
            const Baked& baked = it->second;
            Json& primitive = gltf["meshes"][n.mesh]["primitives"][i];
            primitive["attributes"]["POSITION"] = baked.position;
            if (baked.normal >= 0) primitive["attributes"]["NORMAL"] = baked.normal;
            if (baked.tangent >= 0) primitive["attributes"]["TANGENT"] = baked.tangent;
            for (size_t t = 0; t < p.targets.size(); ++t) {
                std::string targetKey = key + "|";
                for (const auto& [name, index] : p.targets[t]) targetKey += name + "=" + std::to_string(index) + ";";
                auto done = bakedTargets.find(targetKey);
                if (done == bakedTargets.end()) {
                    done = bakedTargets
                               .emplace(targetKey, bakeTarget(model, p.targets[t], baked,
                                                              what + " target " + std::to_string(t), source, bin))
                               .first;
                    ++out.bakedMorphTargets;
                }
                for (const auto& [name, index] : done->second) primitive["targets"][t][name] = index;
            }
        }
    }
}

}  // namespace fa::export_detail
