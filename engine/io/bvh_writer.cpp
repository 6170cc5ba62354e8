#include "bvh_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "error.h"

namespace fa {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

bool safeChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
           c == '-' || c == ':';
}

void append(std::string& out, const char* format, double a, double b, double c) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, format, a, b, c);
    out += buffer;
}

// %.6f, with -0.000000 written as 0.000000 so that the file does not depend on the sign of a zero.
double tidy(double v) { return std::abs(v) < 5e-7 ? 0.0 : v; }

struct Writer {
    const Skeleton& skeleton;
    std::vector<std::string> names;
    std::vector<std::vector<int>> children;
    std::string out;

    void joint(int j, int depth) {
        const std::string pad(depth * 2, ' ');
        const SkeletonJoint& sj = skeleton.joints[j];
        out += pad + (sj.parent < 0 ? "ROOT " : "JOINT ") + names[j] + "\n" + pad + "{\n";
        const Vec3 offset = sj.parent < 0 ? Vec3(0.0) : sj.translation;
        append(out, (pad + "  OFFSET %.6f %.6f %.6f\n").c_str(), tidy(offset.x), tidy(offset.y), tidy(offset.z));
        out += pad + (sj.parent < 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                                    : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
        for (int c : children[j]) joint(c, depth + 1);
        if (children[j].empty()) {
            // Along the bone into this joint, in this joint's own rest frame; straight up for a root.
            Vec3 along = sj.parent < 0 || glm::length(sj.translation) < 1e-9 ? Vec3(0, 1, 0)
                                                                              : glm::normalize(sj.translation);
            along = glm::inverse(sj.rotation) * along;
            const Vec3 end = along * std::max(0.02, 0.5 * glm::length(sj.translation));
            out += pad + "  End Site\n" + pad + "  {\n";
            append(out, (pad + "    OFFSET %.6f %.6f %.6f\n").c_str(), tidy(end.x), tidy(end.y), tidy(end.z));
            out += pad + "  }\n";
        }
        out += pad + "}\n";
    }
};

glm::dmat3 rotationOf(const glm::dmat4& m, size_t frame, size_t joint) {
    const glm::dmat3 r(m);
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(m[i][k]))
                throw InputError("BVH: frame " + std::to_string(frame) + ", joint " + std::to_string(joint) +
                                 ": a transform that is not finite");
    const glm::dmat3 e = glm::transpose(r) * r - glm::dmat3(1.0);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            if (std::abs(e[i][k]) > 1e-6)
                throw InputError("BVH: frame " + std::to_string(frame) + ", joint " + std::to_string(joint) +
                                 ": a transform that is not a rotation (BVH has no scale)");
    return r;
}

}  // namespace

Vec3 eulerZXYDegrees(const glm::dmat3& r) {
    // r = Rz(a) Rx(b) Ry(c); GLM is column-major: r[col][row].
    const double sb = std::clamp(r[1][2], -1.0, 1.0);  // row 2, column 1
    const double b = std::asin(sb);
    double a, c;
    if (std::abs(sb) < 1.0 - 1e-12) {
        a = std::atan2(-r[1][0], r[1][1]);  // -m01, m11
        c = std::atan2(-r[0][2], r[2][2]);  // -m20, m22
    } else {
        a = std::atan2(r[0][1], r[0][0]);  // m10, m00: the whole turn about z
        c = 0.0;
    }
    return Vec3(a, b, c) * kDegrees;
}

std::vector<std::string> bvhJointNames(const Skeleton& skeleton) {
    std::vector<std::string> names(skeleton.joints.size());
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (skeleton.bone[b] >= 0) names[skeleton.bone[b]] = humanBoneName(static_cast<HumanBone>(b));
    std::set<std::string> used(names.begin(), names.end());
    for (size_t j = 0; j < names.size(); ++j) {
        if (!names[j].empty()) continue;
        std::string n = skeleton.joints[j].name;
        for (char& c : n)
            if (!safeChar(c)) c = '_';
        if (n.empty()) n = "joint" + std::to_string(j);
        std::string unique = n;
        for (int k = 2; used.count(unique); ++k) unique = n + "_" + std::to_string(k);
        used.insert(unique);
        names[j] = unique;
    }
    return names;
}

BvhWriter::BvhWriter(const Skeleton& skeleton, size_t frames, double frameTime)
    : skeleton_(skeleton), children_(skeleton.joints.size()), frames_(frames) {
    if (!(frameTime > 0) || !std::isfinite(frameTime)) throw InputError("BVH: the frame time must be positive");
    const size_t n = skeleton.joints.size();
    int roots = 0;
    for (size_t j = 0; j < n; ++j) {
        if (skeleton.joints[j].parent < 0) ++roots;
        else children_[skeleton.joints[j].parent].push_back(static_cast<int>(j));
    }
    if (n == 0 || roots != 1 || skeleton.joints[0].parent >= 0)
        throw InputError("BVH: the skeleton must have one root, its first joint (it has " + std::to_string(roots) + ")");
    Writer w{skeleton, bvhJointNames(skeleton), children_, "HIERARCHY\n"};
    w.joint(0, 0);
    out_ = std::move(w.out);
    std::vector<int> stack{0};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        order_.push_back(j);
        for (auto it = children_[j].rbegin(); it != children_[j].rend(); ++it) stack.push_back(*it);
    }
    char header[96];
    std::snprintf(header, sizeof header, "MOTION\nFrames: %zu\nFrame Time: %.9f\n", frames, frameTime);
    out_ += header;
}

void BvhWriter::frame(const std::vector<glm::dmat4>& world) {
    const size_t f = written_;
    if (world.size() != skeleton_.joints.size())
        throw InputError("BVH: frame " + std::to_string(f) + " has " + std::to_string(world.size()) +
                         " joints, the skeleton " + std::to_string(skeleton_.joints.size()));
    std::string line;
    for (int j : order_) {
        const glm::dmat3 r = rotationOf(world[j], f, j);
        const int parent = skeleton_.joints[j].parent;
        const glm::dmat3 local = parent < 0 ? r : glm::transpose(rotationOf(world[parent], f, parent)) * r;
        if (parent < 0) append(line, "%.6f %.6f %.6f ", tidy(world[j][3].x), tidy(world[j][3].y), tidy(world[j][3].z));
        const Vec3 e = eulerZXYDegrees(local);
        append(line, "%.6f %.6f %.6f ", tidy(e.x), tidy(e.y), tidy(e.z));
    }
    line.back() = '\n';
    out_ += line;
    ++written_;
}

std::string BvhWriter::finish() {
    if (written_ != frames_)
        throw InputError("BVH: " + std::to_string(written_) + " frames written, " + std::to_string(frames_) + " announced");
    return std::move(out_);
}

}  // namespace fa
