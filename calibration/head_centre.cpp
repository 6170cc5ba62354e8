#include "head_centre.h"

#include <algorithm>

namespace fa {

Vec3 HeadCentreGrid::cellCentre(int behind, int side) {
    // Cell centres: behind 2.5 mm .. 197.5 mm, side -97.5 mm .. 97.5 mm.
    return Vec3((side - kSideCells / 2 + 0.5) * kCell, 0.0, (behind + 0.5) * kCell);
}

void HeadCentreGrid::addHmdPose(const Pose& hmd) {
    if (!isFinite(hmd.position)) return;
    const int rows = cells_ ? kBehindCells : 0;
    const int cells = rows * kSideCells;
    if (samples_ == 0) {
        initial_.resize(cells);
        maxDisplacement_.assign(cells, 0.0);
    }
    for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < kSideCells; ++j) {
            const int k = i * kSideCells + j;
            const Vec3 world = transformPoint(hmd, cellCentre(i, j));
            if (samples_ == 0) {
                initial_[k] = world;
            } else {
                maxDisplacement_[k] = std::max(maxDisplacement_[k], glm::distance(world, initial_[k]));
            }
        }
    }
    const glm::dmat3 inverse = glm::transpose(glm::mat3_cast(hmd.rotation));
    sumInverseRotation_ += inverse;
    sumInverseOffset_ += inverse * hmd.position;
    ++samples_;
}

Vec3 HeadCentreGrid::onPlane(const Vec3& pointInStage) const {
    if (samples_ == 0) return Vec3(0.0);
    Vec3 local = (sumInverseRotation_ * pointInStage - sumInverseOffset_) / static_cast<double>(samples_);
    local.y = 0.0;
    return local;
}

int HeadCentreGrid::bestCell() const {
    return static_cast<int>(std::min_element(maxDisplacement_.begin(), maxDisplacement_.end()) -
                            maxDisplacement_.begin());
}

Vec3 HeadCentreGrid::headCentre() const {
    if (samples_ == 0 || !cells_) return Vec3(0.0);
    const int k = bestCell();
    return cellCentre(k / kSideCells, k % kSideCells);
}

double HeadCentreGrid::leastDisplacement() const {
    return samples_ == 0 || !cells_ ? 0.0 : maxDisplacement_[bestCell()];
}

}  // namespace fa
