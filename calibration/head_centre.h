#pragma once
// §3.2.2: the head centre C_head, the point fixed to the HMD that moves least while the head
// rotates, searched on a grid in the plane of the HMD's forward and right vectors.
#include <vector>

#include "pose.h"

namespace fa {

class HeadCentreGrid {
public:
    // Without the grid's cells (`cells` false) only onPlane is kept: the fitted rule's head
    // centre, which needs none of the 1600 cells' per-pose work. headCentre() is then (0, 0, 0).
    explicit HeadCentreGrid(bool cells = true) : cells_(cells) {}

    // session-flow.md: 5 mm cells over 0 to 20 cm behind the HMD and 10 cm to either side.
    static constexpr int kBehindCells = 40;
    static constexpr int kSideCells = 40;
    static constexpr double kCell = 0.005;  // metres

    // Steps 1-3: the first pose fixes G^0; every later pose updates M, the largest
    // displacement of each cell.
    void addHmdPose(const Pose& hmd);

    bool empty() const { return samples_ == 0; }
    // Step 4: the cell with the smallest largest displacement, in the HMD's local frame
    // (+X right, -Z forward, so "behind" is +Z; y = 0, the grid's plane).
    Vec3 headCentre() const;
    // The largest displacement of that cell over the exercise, metres.
    double leastDisplacement() const;

    // A point fixed in the stage (the neck's centre of rotation, fitted to the same poses) as
    // the HMD saw it, on average over the poses, on the grid's plane (y = 0): the head centre
    // of the fitted rule where the neck converged. For a head turning about a fixed pivot it
    // is the point the grid looks for, the pivot's foot on the plane; but the grid's minimum
    // of the largest displacement is decided by the widest movement alone, which is most
    // often a nod, and a nod moves every cell across the head alike, so where the nods are
    // the widest the grid's pick runs to one of its sides (calibration/README.md, "The head
    // centre").
    Vec3 onPlane(const Vec3& pointInStage) const;

    // Cell centres in the HMD's frame.
    static Vec3 cellCentre(int behind, int side);

private:
    int bestCell() const;

    std::vector<Vec3> initial_;       // G^0, stage space
    std::vector<double> maxDisplacement_;  // M
    // Sums over the poses of R^T and of R^T p (the stage-to-HMD transform's parts), for onPlane.
    glm::dmat3 sumInverseRotation_{0.0};
    Vec3 sumInverseOffset_{0.0};
    int samples_ = 0;
    bool cells_ = true;
};

}  // namespace fa
