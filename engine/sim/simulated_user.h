#pragma once
// The simulated user's kinematics: a body state (where the pelvis, torso, head and limbs
// point) to every joint and every device pose, noise free. The scripts of simulation.cpp
// animate the state; this file only knows the body's geometry.
#include <array>

#include "simulated_body.h"

namespace fa {

// Side 0 is the user's left, 1 the right. The body frame: origin on the floor under the
// standing mid-hip point, +X the user's right, +Y up, -Z forward (OpenXR's convention).
struct SimArm {
    Vec3 direction{0, -1, 0};   // shoulder to wrist, torso frame, unit
    double elbowFlex = 0.05;    // radians; a real arm is never quite straight
    bool reach = false;         // when true, the wrist goes to `target` instead
    Vec3 target{0.0};           // body frame
    bool onThigh = false;       // reach for the top of the same side's thigh (squats)
};

struct SimLeg {
    bool planted = true;        // foot on the floor at `ankle`; else the leg swings
    Vec3 ankle{0.0};            // body frame, planted
    double footYaw = 0;         // radians about +Y, planted
    Vec3 swing{0, -1, 0};       // hip to ankle, pelvis frame, unit
    double kneeFlex = 0;        // radians, swinging
};

struct SimBodyState {
    Vec3 origin{0.0};           // stage position of the body frame (y = 0)
    double yaw = 0;             // radians about +Y; 0 faces -Z
    Vec3 pelvisOffset{0.0};     // body frame, from the standing mid-hip point
    Quat pelvisRotation{1, 0, 0, 0};  // body frame
    Quat torsoRotation{1, 0, 0, 0};   // relative to the pelvis, about the lumbar spine
    Quat headRotation{1, 0, 0, 0};    // relative to the torso, about the neck pivot
    std::array<SimArm, 2> arms;
    std::array<SimLeg, 2> legs;
    std::array<bool, 2> trigger{false, false};
};

// Stage-space joints, named as JOINTS.csv names them (VRM humanoid bones, where each bone
// begins). `head` is the head-neck centre of rotation; `neck` the base of the neck.
struct SimJoints {
    Vec3 hips, spine, chest, upperChest, neck, head;
    std::array<Vec3, 2> shoulder, upperArm, lowerArm, hand, upperLeg, lowerLeg, foot, toes;
};

struct SimDevices {
    Pose hmd;                      // view centre, between the eyes
    std::array<Pose, 2> controller; // grip poses
    Pose root;
    std::array<Pose, 2> foot;
};

void solveSimulatedBody(const SimulatedBody& body, const SimBodyState& state, SimJoints& out_joints,
                        SimDevices& out_devices);

Quat yawRotation(double yaw);

}  // namespace fa
