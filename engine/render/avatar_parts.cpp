#include "avatar_parts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "avatar_coarse.h"

namespace fa::render {
namespace {

constexpr int kHead = 0, kTorso = 1, kLeftArm = 2, kRightArm = 3, kLeftLeg = 4, kRightLeg = 5, kParts = 6;

int partOf(HumanBone b) {
    switch (b) {
        case HumanBone::Neck: case HumanBone::Head: case HumanBone::LeftEye: case HumanBone::RightEye: return kHead;
        case HumanBone::LeftUpperArm: case HumanBone::LeftLowerArm: case HumanBone::LeftHand: return kLeftArm;
        case HumanBone::RightUpperArm: case HumanBone::RightLowerArm: case HumanBone::RightHand: return kRightArm;
        case HumanBone::LeftUpperLeg: case HumanBone::LeftLowerLeg: case HumanBone::LeftFoot: case HumanBone::LeftToes:
            return kLeftLeg;
        case HumanBone::RightUpperLeg: case HumanBone::RightLowerLeg: case HumanBone::RightFoot:
        case HumanBone::RightToes: return kRightLeg;
        default: return kTorso;  // hips, spine, chest, upper chest, shoulders
    }
}

}  // namespace

std::vector<int> jointParts(const Skeleton& skeleton) {
    std::vector<int> parts(skeleton.joints.size(), -1);
    for (int b = 0; b < kHumanBoneCount; ++b)
        if (const int j = skeleton.bone[b]; j >= 0 && size_t(j) < parts.size()) parts[size_t(j)] = partOf(HumanBone(b));
    // Parents come first, so one pass hands each other joint its parent's part.
    for (size_t j = 0; j < parts.size(); ++j) {
        if (parts[j] >= 0) continue;
        const int parent = skeleton.joints[j].parent;
        parts[j] = parent >= 0 && size_t(parent) < j ? parts[size_t(parent)] : kTorso;
    }
    return parts;
}

std::vector<AvatarPart> splitIntoParts(std::vector<std::uint32_t>& indices, const std::vector<AvatarVertex>& vertices,
                                       const std::vector<int>& parts) {
    auto partOfVertex = [&](std::uint32_t v) {
        const uint16_t j = leadingJoint(vertices[v]);
        return j < parts.size() ? parts[j] : kTorso;
    };
    std::array<std::vector<std::uint32_t>, kParts> byPart;
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        if (indices[t] < vertices.size() && indices[t + 1] < vertices.size() && indices[t + 2] < vertices.size())
            byPart[size_t(partOfVertex(indices[t]))].insert(byPart[size_t(partOfVertex(indices[t]))].end(),
                                                            indices.begin() + long(t), indices.begin() + long(t) + 3);
    indices.clear();
    std::vector<AvatarPart> out;
    for (const std::vector<std::uint32_t>& triangles : byPart) {
        if (triangles.empty()) continue;
        AvatarPart part;
        part.firstIndex = std::uint32_t(indices.size());
        part.indexCount = std::uint32_t(triangles.size());
        indices.insert(indices.end(), triangles.begin(), triangles.end());
        // Per joint that moves any of the part's vertices: the box of those rest positions,
        // then the sphere about its middle that holds them.
        std::map<uint32_t, std::pair<glm::vec3, glm::vec3>> boxes;
        for (std::uint32_t i : triangles) {
            const AvatarVertex& v = vertices[i];
            for (int k = 0; k < 4; ++k) {
                if (!(v.weights[k] > 0.0f)) continue;
                auto [at, fresh] = boxes.try_emplace(v.joints[k], v.position, v.position);
                if (!fresh) {
                    at->second.first = glm::min(at->second.first, v.position);
                    at->second.second = glm::max(at->second.second, v.position);
                }
            }
        }
        for (const auto& [joint, box] : boxes) {
            PartSphere s{joint, 0.5f * (box.first + box.second), 0.0f};
            for (std::uint32_t i : triangles) s.radius = std::max(s.radius, glm::distance(s.centre, vertices[i].position));
            part.spheres.push_back(s);
        }
        out.push_back(std::move(part));
    }
    return out;
}

bool partMayBeSeen(const AvatarPart& part, const std::vector<glm::mat4>& palette, const glm::mat4& viewProjection) {
    if (part.spheres.empty()) return true;
    auto row = [&](int i) {
        return glm::vec4(viewProjection[0][i], viewProjection[1][i], viewProjection[2][i], viewProjection[3][i]);
    };
    const glm::vec4 planes[6] = {row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1), row(2),
                                 row(3) - row(2)};
    float norms[6];
    for (int k = 0; k < 6; ++k) norms[k] = glm::length(glm::vec3(planes[k]));
    // One pass over the spheres (this runs for every part of every view each frame): the
    // planes some sphere is not wholly beyond. The part is left out if one plane has none.
    unsigned reached = 0;
    for (const PartSphere& s : part.spheres) {
        if (s.joint >= palette.size()) return true;
        const glm::mat4& m = palette[s.joint];
        const float stretch =
            std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
        const glm::vec4 centre(glm::vec3(m * glm::vec4(s.centre, 1.0f)), 1.0f);
        const float radius = stretch * s.radius;
        // A palette that is not finite bounds nothing: drawn, never silently left out.
        if (!std::isfinite(centre.x + centre.y + centre.z + radius)) return true;
        for (int k = 0; k < 6; ++k)
            if (glm::dot(planes[k], centre) >= -radius * norms[k]) reached |= 1u << k;
    }
    return reached == 0x3fu;
}

}  // namespace fa::render
