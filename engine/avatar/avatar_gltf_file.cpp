// Reading a glTF file for avatar_gltf: tinygltf behind our own file access (inside the
// avatar's folder only) with images kept encoded, then the node graph's checks.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>  // tinygltf's writer needs it even under TINYGLTF_NO_FS
#include <limits>

#define TINYGLTF_IMPLEMENTATION
#include "avatar_gltf_detail.h"
#include "atomic_file.h"

namespace fa::gltf_detail {
namespace fs = std::filesystem;

std::string describeNode(const tinygltf::Model& model, int node) {
    return "node " + std::to_string(node) + " '" + model.nodes[node].name + "'";
}

namespace {

// --- Reading the file: tinygltf, reading only inside the avatar's folder. -----------------

struct FileAccess {
    fs::path base;       // weakly canonical; empty: no external files at all
    std::string prefix;  // base as tinygltf joins it to a URI: "dir/"
    std::string refused;
};

// tinygltf looks for base/uri, then ./uri; only the first is ours. `path` is what it joined.
std::optional<fs::path> insideBase(const std::string& path, FileAccess& access) {
    if (access.base.empty()) {
        if (access.refused.empty()) access.refused = "refusing external file '" + path + "': no folder to read it from";
        return std::nullopt;
    }
    if (path.compare(0, access.prefix.size(), access.prefix) != 0) return std::nullopt;  // the ./uri attempt
    const std::string uri = path.substr(access.prefix.size());
    std::error_code error;
    const fs::path full = fs::weakly_canonical(access.base / uri, error);
    const fs::path relative = error ? fs::path("..") : full.lexically_relative(access.base);
    if (relative.empty() || *relative.begin() == ".." || relative == ".") {
        if (access.refused.empty())
            access.refused =
                "refusing external file '" + uri + "': it is outside the avatar's folder " + access.base.string();
        return std::nullopt;
    }
    return full;
}

bool fileExists(const std::string& path, void* user) {
    std::optional<fs::path> full = insideBase(path, *static_cast<FileAccess*>(user));
    std::error_code error;
    return full && fs::is_regular_file(*full, error);
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    std::optional<fs::path> full = insideBase(path, *static_cast<FileAccess*>(user));
    if (!full) return false;
    try {
        const std::string bytes = readWholeFile(*full);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const InputError& e) {
        if (err) *err = e.what();
        return false;
    }
}

bool writeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "the avatar loader writes no files";
    return false;
}

// Keeps an image's encoded bytes; readMaterials decodes the ones a material uses. tinygltf
// does not check an image's buffer view against its buffer, so this does.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
    const auto* model = static_cast<const tinygltf::Model*>(user);
    if (image->bufferView >= 0) {
        const tinygltf::BufferView& view = model->bufferViews[image->bufferView];  // tinygltf checked both indices
        const size_t bufferSize = model->buffers[view.buffer].data.size();
        if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset ||
            view.byteLength > static_cast<size_t>(std::numeric_limits<int>::max())) {
            if (err) *err += "image[" + std::to_string(index) + "]: its buffer view runs past the end of its buffer\n";
            return false;
        }
    }
    if (size > 0) image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf's JSON-to-Value conversion recurses; refuse nesting no glTF needs before it runs.
void checkJsonDepth(const char* json, size_t length, const std::string& source) {
    constexpr int kMaxDepth = 64;
    int depth = 0;
    bool inString = false;
    for (size_t i = 0; i < length; ++i) {
        const char c = json[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth) fail(source, "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    // Some of tinygltf's refusals (a skin without joints) come without a word.
    if (text.empty()) return "no reason given: a required property is missing or of the wrong type";
    std::replace(text.begin(), text.end(), '\n', ';');
    return text;
}

}  // namespace

tinygltf::Model readModel(const std::string& bytes, const std::string& source, const fs::path& baseDir, bool binary) {
    if (bytes.size() > std::numeric_limits<std::uint32_t>::max()) fail(source, "larger than 4 GiB");
    if (binary && bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
        std::uint32_t jsonLength;
        std::memcpy(&jsonLength, bytes.data() + 12, 4);
        checkJsonDepth(bytes.data() + 20, std::min<size_t>(jsonLength, bytes.size() - 20), source);
    } else if (!binary) {
        checkJsonDepth(bytes.data(), bytes.size(), source);
    }
    FileAccess access;
    if (!baseDir.empty()) {
        std::error_code error;
        access.base = fs::weakly_canonical(fs::absolute(baseDir, error), error);
        if (error) fail(source, "cannot resolve the folder " + baseDir.string() + ": " + error.message());
        access.prefix = access.base.string();
        if (access.prefix.back() != '/') access.prefix += '/';
    }
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readFile, &writeFile, &access});
    tinygltf::Model model;
    loader.SetImageLoader(&keepImageBytes, &model);
    std::string err, warn;
    // tinygltf joins a URI to the folder with a '/' unless the folder ends in one: hand it the
    // folder so that the join is exactly access.prefix + uri.
    std::string base = access.prefix;
    if (base.size() > 1) base.pop_back();
    bool ok = false;
    try {
        const auto length = static_cast<unsigned int>(bytes.size());
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                  reinterpret_cast<const unsigned char*>(bytes.data()), length, base)
                    : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), length, base);
    } catch (const std::exception& e) {  // nlohmann's type errors, vector::at, bad_alloc: all from the bytes
        ok = false;
        err = e.what();
    }
    if (!access.refused.empty()) fail(source, access.refused);
    if (!ok)
        fail(source,
             "not a glTF " + std::string(binary ? "binary" : "JSON") + " file tinygltf can read: " + oneLine(err));
    for (const std::string& ext : model.extensionsUsed)
        if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression")
            fail(source, "uses " + ext + ", which this loader does not decompress");
    return model;
}

// --- The node graph. ---------------------------------------------------------------------

namespace {

bool finite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

glm::dmat4 localTransform(const tinygltf::Model& model, int i, const std::string& source) {
    const tinygltf::Node& n = model.nodes[i];
    const std::string what = describeNode(model, i);
    if (!finite(n.matrix) || !finite(n.translation) || !finite(n.rotation) || !finite(n.scale))
        fail(source, what + ": a NaN or infinity in its transform");
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16)
            fail(source, what + ": matrix has " + std::to_string(n.matrix.size()) + " numbers, not 16");
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[4 * c + r];  // column-major, as glTF
        if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
            fail(source, what + ": matrix is not an affine transform");
        return m;
    }
    if ((!n.translation.empty() && n.translation.size() != 3) || (!n.rotation.empty() && n.rotation.size() != 4) ||
        (!n.scale.empty() && n.scale.size() != 3))
        fail(source, what + ": translation, rotation or scale has the wrong number of values");
    glm::dmat4 m(1.0);
    if (!n.translation.empty()) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (!n.rotation.empty()) {
        Quat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
        const double length = glm::length(q);
        if (!(length > 1e-6) || !std::isfinite(length)) fail(source, what + ": rotation is not a unit quaternion");
        m *= glm::mat4_cast(q / length);
    }
    if (!n.scale.empty()) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

NodeGraph buildGraph(const tinygltf::Model& model, const std::string& source) {
    const int count = static_cast<int>(model.nodes.size());
    NodeGraph g;
    g.parent.assign(count, -1);
    for (int i = 0; i < count; ++i) {
        for (int c : model.nodes[i].children) {
            if (c < 0 || c >= count)
                fail(source, describeNode(model, i) + ": child " + std::to_string(c) + " does not exist");
            if (c == i) fail(source, "the node graph has a cycle: " + describeNode(model, i) + " is its own child");
            if (g.parent[c] >= 0)
                fail(source, describeNode(model, c) + " has two parents, nodes " + std::to_string(g.parent[c]) +
                                 " and " + std::to_string(i));
            g.parent[c] = i;
        }
    }
    // One parent each: whatever no root reaches lies on a cycle.
    std::vector<int> order;
    for (int i = 0; i < count; ++i)
        if (g.parent[i] < 0) order.push_back(i);
    for (size_t k = 0; k < order.size(); ++k)
        for (int c : model.nodes[order[k]].children) order.push_back(c);
    if (static_cast<int>(order.size()) < count) {
        std::vector<bool> reached(count, false);
        for (int i : order) reached[i] = true;
        const int first = static_cast<int>(std::find(reached.begin(), reached.end(), false) - reached.begin());
        fail(source, "the node graph has a cycle through " + describeNode(model, first));
    }
    g.global.assign(count, glm::dmat4(1.0));
    for (int i : order) {
        const glm::dmat4 local = localTransform(model, i, source);
        g.global[i] = g.parent[i] < 0 ? local : g.global[g.parent[i]] * local;
        if (!finite(g.global[i])) fail(source, describeNode(model, i) + ": its transform overflows to infinity");
    }
    return g;
}

// Every node of the scene (the default one, else the first, else every root), parents first.
std::vector<int> sceneNodes(const tinygltf::Model& model, const NodeGraph& graph, const std::string& source) {
    std::vector<int> roots;
    if (model.defaultScene >= static_cast<int>(model.scenes.size()))
        fail(source, "the default scene " + std::to_string(model.defaultScene) + " does not exist");
    if (!model.scenes.empty()) {
        const int s = std::max(model.defaultScene, 0);
        for (int r : model.scenes[s].nodes) {
            if (r < 0 || r >= static_cast<int>(model.nodes.size()))
                fail(source,
                     "scene " + std::to_string(s) + " lists node " + std::to_string(r) + ", which does not exist");
            if (graph.parent[r] >= 0)
                fail(source, "scene " + std::to_string(s) + " lists " + describeNode(model, r) +
                                 ", which is a child of node " + std::to_string(graph.parent[r]));
            roots.push_back(r);
        }
    } else {
        for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i)
            if (graph.parent[i] < 0) roots.push_back(i);
    }
    std::vector<bool> seen(model.nodes.size(), false);
    std::vector<int> out;
    for (int r : roots) {
        if (seen[r]) continue;
        const size_t start = out.size();
        out.push_back(r);
        seen[r] = true;
        for (size_t k = start; k < out.size(); ++k)
            for (int c : model.nodes[out[k]].children) seen[c] = true, out.push_back(c);
    }
    return out;
}

}  // namespace fa::gltf_detail
