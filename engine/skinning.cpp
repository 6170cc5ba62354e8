#include "skinning.h"

namespace fa {

std::vector<glm::dmat4> skinningPalette(const std::vector<glm::dmat4>& jointModel, const FittedSkeleton& fitted,
                                        const std::vector<glm::dmat4>& inverseBind) {
    std::vector<glm::dmat4> palette(jointModel.size());
    for (size_t j = 0; j < jointModel.size(); ++j) {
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
        palette[j] = jointModel[j] * stretch * uniform * inverseBind[j];
    }
    return palette;
}

Vec3 skinPoint(const std::vector<glm::dmat4>& palette, const AvatarVertex& v) {
    glm::dvec4 p(0.0);
    const glm::dvec4 rest(glm::dvec3(v.position), 1.0);
    for (int k = 0; k < 4; ++k)
        if (v.weights[k] > 0) p += double(v.weights[k]) * (palette[v.joints[k]] * rest);
    return Vec3(p);
}

}  // namespace fa
