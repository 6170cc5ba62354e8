// glTF 2.0 binary writer: JSON chunk by nlohmann, BIN chunk packed here, little-endian.
#include "glb_writer.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

// stb_image_write for the textures, private to this file.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace fa {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// The BIN chunk and the JSON that describes it, built together.
class GlbBuilder {
public:
    std::string bin;
    json bufferViews = json::array(), accessors = json::array();

    void u8(std::uint8_t v) { bin.push_back(static_cast<char>(v)); }
    void u16(std::uint16_t v) { u8(v & 0xff), u8(v >> 8); }
    void u32(std::uint32_t v) { u16(v & 0xffff), u16(v >> 16); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void align() {
        while (bin.size() % 4) bin.push_back('\0');
    }

    // Opens a buffer view at the next 4-byte boundary; close it once its bytes are written.
    size_t open() {
        align();
        return bin.size();
    }
    int closeView(size_t start, int target) {
        json view = {{"buffer", 0}, {"byteOffset", start}, {"byteLength", bin.size() - start}};
        if (target) view["target"] = target;
        bufferViews.push_back(view);
        return static_cast<int>(bufferViews.size()) - 1;
    }
    int accessor(int view, int componentType, size_t count, const char* type, json extra = json::object()) {
        json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
        a.update(extra);
        accessors.push_back(a);
        return static_cast<int>(accessors.size()) - 1;
    }
};

void appendPng(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

void appendU32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void appendChunk(std::string& out, const std::string& data, std::uint32_t type) {
    appendU32(out, static_cast<std::uint32_t>(data.size()));
    appendU32(out, type);
    out += data;
}

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

// The joints as nodes, parents before children; out_roots: the joints without a parent.
json jointNodes(const Skeleton& sk, std::vector<int>& out_roots) {
    const size_t jointCount = sk.joints.size();
    json nodes = json::array();
    for (size_t i = 0; i < jointCount; ++i) {
        const SkeletonJoint& j = sk.joints[i];
        json node = {{"name", j.name}};
        if (j.translation != Vec3(0.0)) node["translation"] = vec(j.translation);
        const Quat q = glm::normalize(j.rotation);
        if (q != Quat(1, 0, 0, 0)) node["rotation"] = json::array({q.x, q.y, q.z, q.w});
        if (j.scale != Vec3(1.0)) node["scale"] = vec(j.scale);
        nodes.push_back(node);
        if (j.parent < 0) out_roots.push_back(static_cast<int>(i));
        else if (j.parent >= static_cast<int>(i)) throw std::invalid_argument("formatGlb: a parent after its child");
    }
    for (size_t i = 0; i < jointCount; ++i)
        if (sk.joints[i].parent >= 0) nodes[sk.joints[i].parent]["children"].push_back(i);
    return nodes;
}

// Inverse bind matrices, column-major like glm and glTF: their accessor.
int writeInverseBind(GlbBuilder& b, const Avatar& avatar) {
    const size_t start = b.open();
    for (const glm::dmat4& m : avatar.inverseBind)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) b.f32(static_cast<float>(m[c][r]));
    return b.accessor(b.closeView(start, 0), kFloat, avatar.inverseBind.size(), "MAT4");
}

// One primitive's vertex attributes, each its own buffer view: their accessors by name.
json writeAttributes(GlbBuilder& b, const AvatarPrimitive& prim, bool textured, size_t jointCount) {
    const size_t n = prim.vertices.size();
    json attributes;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    size_t start = b.open();
    for (const AvatarVertex& v : prim.vertices) {
        for (int c = 0; c < 3; ++c) b.f32(v.position[c]);
        lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    }
    attributes["POSITION"] = b.accessor(b.closeView(start, kArrayBuffer), kFloat, n, "VEC3",
                                        {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
    start = b.open();
    for (const AvatarVertex& v : prim.vertices) {
        const glm::vec3 unit = glm::normalize(v.normal);
        for (int c = 0; c < 3; ++c) b.f32(unit[c]);
    }
    attributes["NORMAL"] = b.accessor(b.closeView(start, kArrayBuffer), kFloat, n, "VEC3");
    if (textured) {
        start = b.open();
        for (const AvatarVertex& v : prim.vertices) b.f32(v.uv.x), b.f32(v.uv.y);
        attributes["TEXCOORD_0"] = b.accessor(b.closeView(start, kArrayBuffer), kFloat, n, "VEC2");
    }
    start = b.open();
    for (const AvatarVertex& v : prim.vertices)
        for (int c = 0; c < 4; ++c) {
            // glTF: an unused slot (weight 0) has joint 0.
            if (v.joints[c] >= jointCount) throw std::invalid_argument("formatGlb: a joint index beyond the skeleton");
            b.u16(v.weights[c] == 0.0f ? 0 : v.joints[c]);
        }
    attributes["JOINTS_0"] = b.accessor(b.closeView(start, kArrayBuffer), kUnsignedShort, n, "VEC4");
    start = b.open();
    for (const AvatarVertex& v : prim.vertices)
        for (int c = 0; c < 4; ++c) b.f32(v.weights[c]);
    attributes["WEIGHTS_0"] = b.accessor(b.closeView(start, kArrayBuffer), kFloat, n, "VEC4");
    return attributes;
}

// One primitive: its attributes, then its indices (16-bit where the vertices allow).
json writePrimitive(GlbBuilder& b, const Avatar& avatar, const AvatarPrimitive& prim) {
    const size_t n = prim.vertices.size();
    const bool hasMaterial = prim.material >= 0 && prim.material < static_cast<int>(avatar.materials.size());
    const bool textured = hasMaterial && avatar.materials[prim.material].baseColorTexture >= 0;
    const json attributes = writeAttributes(b, prim, textured, avatar.skeleton.joints.size());
    const bool shortIndices = n <= 65535;
    const size_t start = b.open();
    for (std::uint32_t i : prim.indices) {
        if (i >= n) throw std::invalid_argument("formatGlb: an index beyond the vertices");
        if (shortIndices) b.u16(static_cast<std::uint16_t>(i));
        else b.u32(i);
    }
    const int indices = b.accessor(b.closeView(start, kElementArrayBuffer), shortIndices ? kUnsignedShort : kUnsignedInt,
                                   prim.indices.size(), "SCALAR");
    json p = {{"attributes", attributes}, {"indices", indices}, {"mode", 4}};
    if (hasMaterial) p["material"] = prim.material;
    return p;
}

// The materials and what their textures need, the images packed into the BIN chunk.
struct MaterialTables {
    json materials = json::array(), textures = json::array(), images = json::array(), samplers = json::array();
    bool unlit = false;  // some material is KHR_materials_unlit
};

// A material's base colour texture as a PNG image, its sampler and its texture: its index.
size_t writeTexture(GlbBuilder& b, const AvatarTexture& t, const AvatarSampler& s, MaterialTables& out) {
    std::string png;
    if (!stbi_write_png_to_func(appendPng, &png, t.width, t.height, 4, t.rgba.data(), t.width * 4))
        throw std::invalid_argument("formatGlb: a texture that cannot be encoded");
    const size_t start = b.open();
    b.bin += png;
    out.images.push_back({{"bufferView", b.closeView(start, 0)}, {"mimeType", "image/png"}});
    // The material's sampler as it was read (-1, unset, left out: linear, mipmapped).
    json sampler = {{"wrapS", s.wrapS}, {"wrapT", s.wrapT}};
    if (s.magFilter >= 0) sampler["magFilter"] = s.magFilter;
    if (s.minFilter >= 0) sampler["minFilter"] = s.minFilter;
    out.samplers.push_back(sampler);
    out.textures.push_back({{"source", out.images.size() - 1}, {"sampler", out.samplers.size() - 1}});
    return out.textures.size() - 1;
}

MaterialTables writeMaterials(GlbBuilder& b, const Avatar& avatar) {
    MaterialTables out;
    for (const AvatarMaterial& m : avatar.materials) {
        json pbr = {{"baseColorFactor", {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a}},
                    {"metallicFactor", 0.0},
                    {"roughnessFactor", 0.8}};
        if (m.baseColorTexture >= 0 && m.baseColorTexture < static_cast<int>(avatar.textures.size()))
            pbr["baseColorTexture"] = {
                {"index", writeTexture(b, avatar.textures[m.baseColorTexture], m.baseColorSampler, out)}};
        json material = {{"name", m.name}, {"pbrMetallicRoughness", pbr}};
        if (m.alphaMode != AlphaMode::Opaque) material["alphaMode"] = m.alphaMode == AlphaMode::Mask ? "MASK" : "BLEND";
        if (m.alphaMode == AlphaMode::Mask) material["alphaCutoff"] = m.alphaCutoff;
        if (m.doubleSided) material["doubleSided"] = true;
        if (m.unlit) material["extensions"] = {{"KHR_materials_unlit", json::object()}};
        out.unlit = out.unlit || m.unlit;
        out.materials.push_back(material);
    }
    return out;
}

// The glTF JSON: the asset, the skin over every joint, the mesh node (where there is a mesh), the
// scene, and the tables the BIN chunk was described in.
json gltfDocument(const Avatar& avatar, json nodes, const std::vector<int>& roots, int ibm, const json& primitives,
                  const MaterialTables& m, const GlbBuilder& b) {
    const Skeleton& sk = avatar.skeleton;
    const size_t jointCount = sk.joints.size();
    json gltf;
    gltf["asset"] = {{"version", "2.0"},
                     {"generator", "fitted-avatars make-avatar"},
                     {"extras",
                      {{"model_space", "metres, +Y up, facing -Z with the right hand toward +X, floor at y = 0"},
                       {"eye_height", sk.eyeHeight},
                       {"eye_height_source", sk.eyeHeightSource}}}};
    const int meshNode = static_cast<int>(jointCount);
    json skin = {{"joints", json::array()}, {"inverseBindMatrices", ibm}};
    for (size_t i = 0; i < jointCount; ++i) skin["joints"].push_back(i);
    if (roots.size() == 1) skin["skeleton"] = roots[0];
    gltf["skins"] = json::array({skin});
    json sceneNodes = json::array();
    for (int r : roots) sceneNodes.push_back(r);
    if (!primitives.empty()) {
        nodes.push_back({{"name", avatar.name.empty() ? "avatar" : avatar.name}, {"mesh", 0}, {"skin", 0}});
        gltf["meshes"] = json::array({{{"name", "body"}, {"primitives", primitives}}});
        sceneNodes.push_back(meshNode);
    }
    gltf["nodes"] = nodes;
    gltf["scenes"] = json::array({{{"nodes", sceneNodes}}});
    gltf["scene"] = 0;
    if (!m.materials.empty()) gltf["materials"] = m.materials;
    if (!m.images.empty()) {
        gltf["images"] = m.images;
        gltf["textures"] = m.textures;
        gltf["samplers"] = m.samplers;
    }
    if (m.unlit) gltf["extensionsUsed"] = json::array({"KHR_materials_unlit"});
    gltf["accessors"] = b.accessors;
    gltf["bufferViews"] = b.bufferViews;
    gltf["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    return gltf;
}

}  // namespace

std::string formatGlb(const Avatar& avatar) {
    const size_t jointCount = avatar.skeleton.joints.size();
    if (jointCount == 0 || jointCount > std::numeric_limits<std::uint16_t>::max())
        throw std::invalid_argument("formatGlb: a skeleton of " + std::to_string(jointCount) + " joints");
    if (avatar.inverseBind.size() != jointCount)
        throw std::invalid_argument("formatGlb: one inverse bind matrix per joint is needed");

    GlbBuilder b;
    std::vector<int> roots;
    json nodes = jointNodes(avatar.skeleton, roots);
    const int ibm = writeInverseBind(b, avatar);
    json primitives = json::array();
    for (const AvatarPrimitive& prim : avatar.primitives)
        if (!prim.vertices.empty() && !prim.indices.empty()) primitives.push_back(writePrimitive(b, avatar, prim));
    const MaterialTables materials = writeMaterials(b, avatar);
    b.align();

    std::string text = gltfDocument(avatar, std::move(nodes), roots, ibm, primitives, materials, b).dump();
    while (text.size() % 4) text.push_back(' ');  // JSON chunks pad with spaces
    std::string out;
    appendU32(out, 0x46546C67);  // "glTF"
    appendU32(out, 2);
    appendU32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + b.bin.size()));
    appendChunk(out, text, 0x4E4F534A);   // "JSON"
    appendChunk(out, b.bin, 0x004E4942);  // "BIN\0"
    return out;
}

}  // namespace fa
