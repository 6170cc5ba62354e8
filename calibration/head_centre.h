#pragma once
// §3.2.2: the head centre C_head, the point fixed to the HMD that moves least while the head
// rotates, searched on a grid in the plane of the HMD's forward and right vectors.
#include <vector>

#include "pose.h"

namespace fa {

class HeadCentreGrid {
public:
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

    // Cell centres in the HMD's frame.
    static Vec3 cellCentre(int behind, int side);

private:
    int bestCell() const;

    std::vector<Vec3> initial_;       // G^0, stage space
    std::vector<double> maxDisplacement_;  // M
    int samples_ = 0;
};

}  // namespace fa
