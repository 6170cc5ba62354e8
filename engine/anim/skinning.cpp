#include "skinning.h"

#include <stdexcept>

#include "affine_products.h"

namespace fa {
namespace {

// The part of joint j's palette matrix that the pose does not change.
glm::dmat4 bindSide(const FittedSkeleton& fitted, const std::vector<glm::dmat4>& inverseBind, size_t j) {
    glm::dmat4 stretch(1.0);
    if (j < fitted.boneStretch.size() && fitted.boneStretch[j] != 1.0) {
        // I + (f - 1) a a^T in the joint's rest frame: lengthen along the bone only.
        const Vec3 a = fitted.boneAxis[j];
        const glm::dmat3 s = glm::dmat3(1.0) + (fitted.boneStretch[j] - 1.0) * glm::outerProduct(a, a);
        stretch = glm::dmat4(s);
    }
    // The inverse bind is the unfitted rest frame; the fitted rest frame differs from it
    // only by the uniform scale, which the joint's translation already carries, so the
    // vertices are first taken to the joint's frame at the avatar's own size and scaled.
    const glm::dmat4 uniform = glm::scale(glm::dmat4(1.0), Vec3(fitted.uniformScale));
    return stretch * uniform * inverseBind[j];
}

}  // namespace

std::vector<glm::dmat4> skinningPalette(const std::vector<glm::dmat4>& jointModel, const FittedSkeleton& fitted,
                                        const std::vector<glm::dmat4>& inverseBind) {
    std::vector<glm::dmat4> palette(jointModel.size());
    for (size_t j = 0; j < jointModel.size(); ++j) palette[j] = jointModel[j] * bindSide(fitted, inverseBind, j);
    return palette;
}

SkinningPalette::SkinningPalette(const FittedSkeleton& fitted, const std::vector<glm::dmat4>& inverseBind) {
    bindSide_.reserve(inverseBind.size());
    for (size_t j = 0; j < inverseBind.size(); ++j) {
        glm::mat4 b(bindSide(fitted, inverseBind, j));
        // Inverse binds are affine; inverting them may leave rounding in the last row, which
        // is set exactly so that run() can skip it. A projective one keeps the general product.
        const glm::vec4 lastRow(b[0][3], b[1][3], b[2][3], b[3][3]);
        if (glm::length(lastRow - glm::vec4(0, 0, 0, 1)) < 1e-6f) {
            for (int k = 0; k < 3; ++k) b[k][3] = 0.0f;
            b[3][3] = 1.0f;
        } else {
            affine_ = false;
        }
        bindSide_.push_back(b);
    }
}

void SkinningPalette::run(std::span<const glm::mat4> jointModel, std::span<glm::mat4> out_palette) const {
    if (jointModel.size() != bindSide_.size() || out_palette.size() != bindSide_.size())
        throw std::logic_error("SkinningPalette::run: spans are not jointCount() long");
    // Affine binds (every avatar's, in practice) take the batched product, which skips the last
    // row; a projective one keeps the general product.
    if (affine_) {
        multiplyAffine(jointModel.data(), nullptr, bindSide_.data(), out_palette.data(), nullptr, bindSide_.size());
        return;
    }
    for (size_t j = 0; j < bindSide_.size(); ++j) {
        const glm::mat4& a = jointModel[j];
        const glm::mat4& b = bindSide_[j];
        for (int k = 0; k < 4; ++k) out_palette[j][k] = a[0] * b[k][0] + a[1] * b[k][1] + a[2] * b[k][2] + a[3] * b[k][3];
    }
}

Vec3 skinPoint(const std::vector<glm::dmat4>& palette, const AvatarVertex& v) {
    glm::dvec4 p(0.0);
    const glm::dvec4 rest(glm::dvec3(v.position), 1.0);
    for (int k = 0; k < 4; ++k)
        if (v.weights[k] > 0) p += double(v.weights[k]) * (palette[v.joints[k]] * rest);
    return Vec3(p);
}

}  // namespace fa
