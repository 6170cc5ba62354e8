// The meshes and materials of a glTF avatar: accessors read with every bound checked, skinned
// vertices posed into the rest pose in file space, base-colour textures decoded to RGBA8
// (avatar_gltf.h describes the conventions).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>

#include "avatar_gltf_detail.h"
#include "image_decode.h"

namespace fa::gltf_detail {
namespace {

// An accessor without a buffer view is zeros (plus its sparse values): its count costs
// memory without costing file size, so it is bounded. And the whole avatar is bounded in
// vertices; a real one has a few hundred thousand.
constexpr size_t kMaxZeroFilledCount = size_t(1) << 20;
constexpr size_t kMaxVertices = size_t(1) << 23;
// Decoded base-colour textures, all together: sixteen 4096 x 4096 RGBA8 images.
constexpr size_t kMaxTextureBytes = size_t(1) << 30;

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;  // MAT2 and MAT3 carry column padding; no attribute we read uses them
    }
}

size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

double readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = static_cast<std::int8_t>(*p);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

// `count` elements of `size` bytes, `stride` apart, from `offset` in `view`: a pointer to
// the first, or an InputError when any byte lies outside the view or the view outside its
// buffer.
const unsigned char* viewBytes(const tinygltf::Model& model, int viewIndex, size_t offset, size_t count, size_t size,
                               size_t stride, const std::string& what, const std::string& source) {
    if (viewIndex < 0 || viewIndex >= static_cast<int>(model.bufferViews.size()))
        fail(source, what + ": buffer view " + std::to_string(viewIndex) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[viewIndex];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
        fail(source, what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const size_t bufferSize = model.buffers[view.buffer].data.size();
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
        fail(source, what + ": buffer view " + std::to_string(viewIndex) + " runs past the end of its buffer");
    if (count == 0) return nullptr;
    // offset + stride * (count - 1) + size <= byteLength, without overflow.
    const size_t length = view.byteLength;
    if (offset > length || size > length - offset || (count - 1) > (length - offset - size) / stride)
        fail(source, what + ": reads past the end of buffer view " + std::to_string(viewIndex));
    return model.buffers[view.buffer].data.data() + view.byteOffset + offset;
}

}  // namespace

// The accessor as count x components doubles (integer components normalised where the
// accessor says so), sparse substitution applied; every float finite.
std::vector<double> readAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule,
                                 const std::string& what, const std::string& source, int* outComponents) {
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        fail(source, what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[index];
    if (std::find(rule.types.begin(), rule.types.end(), a.type) == rule.types.end())
        fail(source, name + ": element type " + std::to_string(a.type) + " is not one this attribute allows");
    if (std::find(rule.componentTypes.begin(), rule.componentTypes.end(), a.componentType) == rule.componentTypes.end())
        fail(source,
             name + ": component type " + std::to_string(a.componentType) + " is not one this attribute allows");
    const int components = componentCount(a.type);
    const size_t size = componentSize(a.componentType);
    const size_t elementSize = size * components;
    if (a.bufferView < 0 && a.count > kMaxZeroFilledCount)
        fail(source, name + ": " + std::to_string(a.count) + " elements without a buffer view");
    if (outComponents) *outComponents = components;

    std::vector<double> out;
    if (a.bufferView >= 0) {
        size_t stride = elementSize;
        if (a.bufferView < static_cast<int>(model.bufferViews.size()) &&
            model.bufferViews[a.bufferView].byteStride != 0) {
            stride = model.bufferViews[a.bufferView].byteStride;
            if (stride < elementSize)
                fail(source, name + ": byte stride " + std::to_string(stride) + " is shorter than an element");
        }
        const unsigned char* p =
            viewBytes(model, a.bufferView, a.byteOffset, a.count, elementSize, stride, name, source);
        out.resize(a.count * components);
        for (size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < components; ++c)
                out[i * components + c] = readComponent(p + i * stride + c * size, a.componentType, a.normalized);
    } else {
        out.assign(a.count * components, 0.0);
    }

    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        if (s.count < 1 || static_cast<size_t>(s.count) > a.count || s.indices.byteOffset < 0 ||
            s.values.byteOffset < 0)
            fail(source, name + ": malformed sparse substitution");
        const size_t indexSize = componentSize(s.indices.componentType);
        if (s.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || indexSize == 0)
            fail(source, name + ": sparse indices of component type " + std::to_string(s.indices.componentType));
        const size_t n = static_cast<size_t>(s.count);
        const unsigned char* ip = viewBytes(model, s.indices.bufferView, s.indices.byteOffset, n, indexSize, indexSize,
                                            name + " sparse indices", source);
        const unsigned char* vp = viewBytes(model, s.values.bufferView, s.values.byteOffset, n, elementSize,
                                            elementSize, name + " sparse values", source);
        for (size_t k = 0; k < n; ++k) {
            const double target = readComponent(ip + k * indexSize, s.indices.componentType, false);
            if (target >= static_cast<double>(a.count))
                fail(source,
                     name + ": sparse index " + std::to_string(static_cast<std::uint64_t>(target)) + " out of range");
            const size_t i = static_cast<size_t>(target);
            for (int c = 0; c < components; ++c)
                out[i * components + c] = readComponent(vp + k * elementSize + c * size, a.componentType, a.normalized);
        }
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            fail(source, name + ": element " + std::to_string(i / components) + " is a NaN or infinity");
    return out;
}


namespace {

int attribute(const tinygltf::Primitive& p, const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

// The joint a rigidly bound vertex of `node` follows: the node's own, else its nearest
// ancestor's, else -1.
int jointAtOrAbove(int node, const NodeGraph& graph, const SkeletonNodes& skeleton) {
    for (int n = node; n >= 0; n = graph.parent[n])
        if (skeleton.jointOfNode[n] >= 0) return skeleton.jointOfNode[n];
    return -1;
}

// The triangle list of a primitive: its indices (or 0..n-1), strips and fans unrolled.
std::vector<std::uint32_t> triangles(const tinygltf::Model& model, const tinygltf::Primitive& p, size_t vertexCount,
                                     const std::string& what, const std::string& source) {
    std::vector<std::uint32_t> order;
    if (p.indices >= 0) {
        const std::vector<double> raw = readAccessor(model, p.indices, kIndexRule, what + " indices", source);
        order.reserve(raw.size());
        for (double v : raw) {
            if (v >= static_cast<double>(vertexCount))
                fail(source, what + ": index " + std::to_string(static_cast<std::uint64_t>(v)) + " is beyond its " +
                                 std::to_string(vertexCount) + " vertices");
            order.push_back(static_cast<std::uint32_t>(v));
        }
    } else {
        order.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            fail(source, what + ": " + std::to_string(order.size()) + " indices do not make whole triangles");
        return order;
    }
    std::vector<std::uint32_t> out;
    for (size_t i = 2; i < order.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            out.insert(out.end(), {order[0], order[i - 1], order[i]});
        } else if (i % 2 == 0) {  // strip: every other triangle turns the other way
            out.insert(out.end(), {order[i - 2], order[i - 1], order[i]});
        } else {
            out.insert(out.end(), {order[i - 1], order[i - 2], order[i]});
        }
    }
    return out;
}

// Area-weighted smooth normals over the triangles that share each vertex.
void computeNormals(AvatarPrimitive& prim) {
    std::vector<glm::dvec3> sum(prim.vertices.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
        const std::uint32_t i0 = prim.indices[t], i1 = prim.indices[t + 1], i2 = prim.indices[t + 2];
        const glm::dvec3 a = prim.vertices[i0].position, b = prim.vertices[i1].position, c = prim.vertices[i2].position;
        const glm::dvec3 n = glm::cross(b - a, c - a);  // length: twice the area
        sum[i0] += n, sum[i1] += n, sum[i2] += n;
    }
    for (size_t i = 0; i < sum.size(); ++i) {
        const double length = glm::length(sum[i]);
        prim.vertices[i].normal = length > 0 ? glm::vec3(sum[i] / length) : glm::vec3(0, 1, 0);
    }
}

// Transpose of the cofactor matrix, scaled by the determinant's sign: the inverse transpose
// up to a positive factor, so it maps normals even where the matrix is singular.
glm::dmat3 normalMatrix(const glm::dmat3& m) {
    glm::dmat3 c;
    c[0] = glm::cross(m[1], m[2]);
    c[1] = glm::cross(m[2], m[0]);
    c[2] = glm::cross(m[0], m[1]);
    return glm::determinant(m) < 0 ? -c : c;
}

struct Binding {
    const std::vector<glm::dmat4>* skinMatrices = nullptr;  // per skin joint; null: rigid
    const std::vector<int>* skinJoints = nullptr;           // per skin joint: skeleton joint
    glm::dmat4 nodeGlobal{1.0};                             // where the mesh node puts unweighted vertices
    int rigidJoint = 0;
};

AvatarPrimitive readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& p, const Binding& bind,
                              const std::string& what, const std::string& source) {
    const int positionIndex = attribute(p, "POSITION");
    if (positionIndex < 0) fail(source, what + " has no POSITION");
    const std::vector<double> pos = readAccessor(model, positionIndex, kVec3Rule, what + " POSITION", source);
    const size_t n = pos.size() / 3;
    std::vector<double> nor, uv, joints, weights;
    if (int i = attribute(p, "NORMAL"); i >= 0) nor = readAccessor(model, i, kVec3Rule, what + " NORMAL", source);
    if (int i = attribute(p, "TEXCOORD_0"); i >= 0) uv = readAccessor(model, i, kUvRule, what + " TEXCOORD_0", source);
    if (bind.skinMatrices) {
        const int j = attribute(p, "JOINTS_0"), w = attribute(p, "WEIGHTS_0");
        if (j >= 0 && w >= 0) {
            joints = readAccessor(model, j, kJointsRule, what + " JOINTS_0", source);
            weights = readAccessor(model, w, kWeightsRule, what + " WEIGHTS_0", source);
        }
    }
    if ((!nor.empty() && nor.size() != 3 * n) || (!uv.empty() && uv.size() != 2 * n) ||
        (!joints.empty() && joints.size() != 4 * n) || (!weights.empty() && weights.size() != 4 * n))
        fail(source, what + ": attributes of different lengths");

    AvatarPrimitive out;
    out.vertices.resize(n);
    const glm::dmat3 rigidNormal = normalMatrix(glm::dmat3(bind.nodeGlobal));
    for (size_t v = 0; v < n; ++v) {
        AvatarVertex& vert = out.vertices[v];
        const glm::dvec4 local(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0);
        glm::dmat4 m = bind.nodeGlobal;
        glm::dmat3 nm = rigidNormal;
        double wsum = 0;
        if (!weights.empty()) {
            for (int k = 0; k < 4; ++k) {
                if (weights[4 * v + k] < 0)
                    fail(source, what + ": vertex " + std::to_string(v) + " has a negative weight");
                wsum += weights[4 * v + k];
            }
        }
        if (wsum > 1e-9) {
            m = glm::dmat4(0.0);
            for (int k = 0; k < 4; ++k) {
                const double w = weights[4 * v + k] / wsum;
                const double j = joints[4 * v + k];
                if (w == 0) {
                    vert.joints[k] = 0, vert.weights[k] = 0;
                    continue;
                }
                if (j >= static_cast<double>(bind.skinMatrices->size()))
                    fail(source, what + ": vertex " + std::to_string(v) + " uses joint " +
                                     std::to_string(static_cast<int>(j)) + " of a skin with " +
                                     std::to_string(bind.skinMatrices->size()) + " joints");
                const size_t ji = static_cast<size_t>(j);
                m += w * (*bind.skinMatrices)[ji];
                vert.joints[k] = static_cast<std::uint16_t>((*bind.skinJoints)[ji]);
                vert.weights[k] = static_cast<float>(w);
            }
            nm = normalMatrix(glm::dmat3(m));
        } else {
            vert.joints = glm::u16vec4(bind.rigidJoint, 0, 0, 0);
            vert.weights = glm::vec4(1, 0, 0, 0);
        }
        vert.position = glm::vec3(m * local);
        if (!nor.empty()) {
            const glm::dvec3 normal = nm * glm::dvec3(nor[3 * v], nor[3 * v + 1], nor[3 * v + 2]);
            const double length = glm::length(normal);
            vert.normal = length > 0 ? glm::vec3(normal / length) : glm::vec3(0, 1, 0);
        }
        if (!uv.empty()) vert.uv = glm::vec2(uv[2 * v], uv[2 * v + 1]);
        if (!std::isfinite(vert.position.x) || !std::isfinite(vert.position.y) || !std::isfinite(vert.position.z))
            fail(source, what + ": vertex " + std::to_string(v) + " overflows under its transforms");
    }
    out.indices = triangles(model, p, n, what, source);
    // A mirroring node transform turns the winding (glTF 3.7.2.1).
    if (!bind.skinMatrices && glm::determinant(glm::dmat3(bind.nodeGlobal)) < 0)
        for (size_t t = 0; t + 2 < out.indices.size(); t += 3) std::swap(out.indices[t + 1], out.indices[t + 2]);
    if (nor.empty()) computeNormals(out);
    if (p.material >= static_cast<int>(model.materials.size()))
        fail(source, what + ": material " + std::to_string(p.material) + " does not exist");
    out.material = std::max(p.material, -1);
    return out;
}

// The inverse bind matrices of a skin (identity where the skin has none) times its joints'
// global transforms: each skin joint's skinning matrix in the rest pose.
std::vector<glm::dmat4> restSkinMatrices(const tinygltf::Model& model, int skinIndex, const NodeGraph& graph,
                                         const std::string& source) {
    const tinygltf::Skin& skin = model.skins[skinIndex];
    const std::string what = "skin " + std::to_string(skinIndex) + " inverseBindMatrices";
    std::vector<double> ibm;
    if (skin.inverseBindMatrices >= 0) {
        ibm = readAccessor(model, skin.inverseBindMatrices, kMatrixRule, what, source);
        if (ibm.size() < 16 * skin.joints.size())
            fail(source, what + ": " + std::to_string(ibm.size() / 16) + " matrices for " +
                             std::to_string(skin.joints.size()) + " joints");
    }
    std::vector<glm::dmat4> out(skin.joints.size());
    for (size_t k = 0; k < skin.joints.size(); ++k) {
        glm::dmat4 inverseBind(1.0);
        if (!ibm.empty())
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) inverseBind[c][r] = ibm[16 * k + 4 * c + r];  // column-major, as glTF
        out[k] = graph.global[skin.joints[k]] * inverseBind;
    }
    return out;
}

// The base-colour image as RGBA8, or -1 where it is in a format we do not decode.
int decodeTexture(const tinygltf::Model& model, int imageIndex, const std::string& source, Avatar& avatar,
                  std::map<int, int>& decoded) {
    if (auto it = decoded.find(imageIndex); it != decoded.end()) return it->second;
    const tinygltf::Image& image = model.images[imageIndex];
    if (image.image.empty() && !image.uri.empty())
        fail(source, "image " + std::to_string(imageIndex) + ": cannot read '" + image.uri + "'");
    int result = -1;
    const std::uint8_t* bytes = image.image.data();
    if (isPng(bytes, image.image.size()) || isJpeg(bytes, image.image.size())) {
        DecodedImage pixels = decodeImage(bytes, image.image.size());
        if (!pixels.error.empty())
            fail(source, "image " + std::to_string(imageIndex) + " '" + image.name + "' does not decode: " + pixels.error);
        size_t total = pixels.rgba.size();
        for (const AvatarTexture& t : avatar.textures) total += t.rgba.size();
        if (total > kMaxTextureBytes) fail(source, "base-colour textures of more than 1 GiB decoded");
        AvatarTexture texture;
        texture.width = pixels.width, texture.height = pixels.height;
        texture.rgba = std::move(pixels.rgba);
        result = static_cast<int>(avatar.textures.size());
        avatar.textures.push_back(std::move(texture));
    }
    decoded[imageIndex] = result;
    return result;
}

}  // namespace

std::vector<AvatarPrimitive> readPrimitives(const tinygltf::Model& model, const NodeGraph& graph,
                                            const SkeletonNodes& skeleton, const std::vector<int>& meshNodes,
                                            const FirstPersonUses& uses, const std::string& source) {
    std::vector<AvatarPrimitive> out;
    std::map<int, std::vector<glm::dmat4>> skinMatrices;
    std::map<int, std::vector<int>> skinJoints;
    size_t vertexCount = 0;
    for (int node : meshNodes) {
        const tinygltf::Node& n = model.nodes[node];
        if (n.mesh < 0 || n.mesh >= static_cast<int>(model.meshes.size()))
            fail(source, describeNode(model, node) + ": mesh " + std::to_string(n.mesh) + " does not exist");
        Binding bind;
        bind.nodeGlobal = graph.global[node];
        bind.rigidJoint = jointAtOrAbove(node, graph, skeleton);
        if (n.skin >= 0) {  // the caller checked the index and put the skin's joints in the skeleton
            if (!skinMatrices.count(n.skin)) {
                skinMatrices[n.skin] = restSkinMatrices(model, n.skin, graph, source);
                std::vector<int>& joints = skinJoints[n.skin];
                for (int j : model.skins[n.skin].joints) joints.push_back(skeleton.jointOfNode[j]);
            }
            bind.skinMatrices = &skinMatrices[n.skin];
            bind.skinJoints = &skinJoints[n.skin];
            if (bind.rigidJoint < 0) bind.rigidJoint = skeleton.firstJoint;
        } else if (bind.rigidJoint < 0) {
            continue;  // an unskinned mesh outside the skeleton: not part of the avatar
        }
        const tinygltf::Mesh& mesh = model.meshes[n.mesh];
        for (size_t i = 0; i < mesh.primitives.size(); ++i) {
            const tinygltf::Primitive& p = mesh.primitives[i];
            const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN)
                continue;  // points and lines: nothing to draw on a body
            const std::string what =
                "mesh " + std::to_string(n.mesh) + " '" + mesh.name + "' primitive " + std::to_string(i);
            out.push_back(readPrimitive(model, p, bind, what, source));
            if (auto u = uses.byNode.find(node); u != uses.byNode.end()) out.back().firstPerson = u->second;
            else if (auto m = uses.byMesh.find(n.mesh); m != uses.byMesh.end()) out.back().firstPerson = m->second;
            vertexCount += out.back().vertices.size();
            if (vertexCount > kMaxVertices)
                fail(source, "more than " + std::to_string(kMaxVertices) + " vertices; not an avatar");
        }
    }
    return out;
}

namespace {

// A texture's sampler, its values checked against glTF's lists (a value outside them is
// refused rather than guessed at).
AvatarSampler readSampler(const tinygltf::Sampler& s, const std::string& source, const std::string& what) {
    auto check = [&](int value, std::initializer_list<int> allowed, const char* field) {
        for (int a : allowed)
            if (value == a) return value;
        fail(source, what + ": " + field + " " + std::to_string(value) + " is not one of glTF's");
    };
    AvatarSampler out;
    out.magFilter = check(s.magFilter, {-1, 9728, 9729}, "magFilter");
    out.minFilter = check(s.minFilter, {-1, 9728, 9729, 9984, 9985, 9986, 9987}, "minFilter");
    out.wrapS = check(s.wrapS, {33071, 33648, 10497}, "wrapS");
    out.wrapT = check(s.wrapT, {33071, 33648, 10497}, "wrapT");
    return out;
}

}  // namespace

void readMaterials(const tinygltf::Model& model, const std::string& source, Avatar& avatar) {
    std::map<int, int> decoded;  // image -> Avatar::textures index
    for (size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string what = "material " + std::to_string(i) + " '" + m.name + "'";
        AvatarMaterial out;
        out.name = m.name;
        const std::vector<double>& factor = m.pbrMetallicRoughness.baseColorFactor;
        if (factor.size() != 4) fail(source, what + ": baseColorFactor is not four numbers");
        for (int c = 0; c < 4; ++c) {
            if (!std::isfinite(factor[c])) fail(source, what + ": baseColorFactor is not finite");
            out.baseColor[c] = static_cast<float>(factor[c]);
        }
        if (const int t = m.pbrMetallicRoughness.baseColorTexture.index; t >= 0) {
            if (t >= static_cast<int>(model.textures.size()))
                fail(source, what + ": baseColorTexture " + std::to_string(t) + " does not exist");
            const int image = model.textures[t].source;
            if (image >= static_cast<int>(model.images.size()))
                fail(source, what + ": texture " + std::to_string(t) + " has image " + std::to_string(image) +
                                 ", which does not exist");
            if (image >= 0) out.baseColorTexture = decodeTexture(model, image, source, avatar, decoded);
            if (const int s = model.textures[t].sampler; s >= 0) {
                if (s >= static_cast<int>(model.samplers.size()))
                    fail(source, what + ": texture " + std::to_string(t) + " has sampler " + std::to_string(s) +
                                     ", which does not exist");
                out.baseColorSampler = readSampler(model.samplers[s], source, what + ": sampler " + std::to_string(s));
            }
        }
        if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
        else if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
        else if (m.alphaMode != "OPAQUE")
            fail(source, what + ": alphaMode '" + m.alphaMode + "' is not OPAQUE, MASK or BLEND");
        if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0)
            fail(source, what + ": alphaCutoff " + std::to_string(m.alphaCutoff) + " is not a number of 0 or more");
        out.alphaCutoff = static_cast<float>(m.alphaCutoff);
        out.doubleSided = m.doubleSided;
        out.unlit = m.extensions.count("KHR_materials_unlit") > 0;
        avatar.materials.push_back(std::move(out));
    }
}

}  // namespace fa::gltf_detail
