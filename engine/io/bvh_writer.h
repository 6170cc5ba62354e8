#pragma once
// BVH (Biovision hierarchy), the motion format Blender, MotionBuilder, Maya and most
// retargeting tools read: a skeleton's hierarchy with each joint's offset from its parent,
// then one line of channel values a frame. What `animate --bvh` writes (app/README.md).
//
// The form written: Y up, metres (the stage's frame and unit: import at scale 1, or 100 for
// a tool that wants centimetres), the root with 6 channels (Xposition Yposition Zposition
// Zrotation Xrotation Yrotation) and every other joint 3 (Zrotation Xrotation Yrotation), in
// degrees. A joint's channels give its rotation relative to its parent as R = Rz * Rx * Ry
// (applied in the listed order, the convention Blender and MotionBuilder read); the root's
// position is in the stage. OFFSETs are the skeleton's rest translations, so that every
// frame's joints land where the rigid skeleton puts them. Humanoid joints are named by their
// VRM bone name (JOINTS.csv's names), the others by their node names made safe for the
// format (letters, digits, '_', '.', '-' and ':'; anything else becomes '_', duplicates get
// "_2", "_3", ...). A joint with no child ends in an End Site along its bone, 2 cm at least.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "humanoid.h"

namespace fa {

// Frame by frame, as the motion is solved: the header needs the number of frames first.
class BvhWriter {
public:
    // `frameTime` in seconds. Throws InputError for a skeleton without exactly one root (its
    // first joint) or a frame time that is not positive.
    BvhWriter(const Skeleton& skeleton, size_t frames, double frameTime);
    // Joint j's transform in the stage, `world[j]`, one per skeleton joint: rigid (rotation and
    // position only, as the pose solver gives them). Throws InputError for a frame of the wrong
    // size or a transform that is not rigid or not finite.
    void frame(const std::vector<glm::dmat4>& world);
    // The whole file; throws InputError where fewer or more frames came than were announced.
    std::string finish();

private:
    const Skeleton& skeleton_;
    std::vector<std::vector<int>> children_;
    std::vector<int> order_;  // the joints in the hierarchy's (depth-first) order
    size_t frames_ = 0, written_ = 0;
    std::string out_;
};

// The angles (a, b, c), in degrees, of a rotation r = Rz(a) * Rx(b) * Ry(c), with b in
// [-90, 90]; at b = +-90 (gimbal lock) c is 0.
Vec3 eulerZXYDegrees(const glm::dmat3& r);

// The names formatBvh gives the skeleton's joints, by joint index.
std::vector<std::string> bvhJointNames(const Skeleton& skeleton);

}  // namespace fa
