#pragma once
// The simulated user's movements, shared by the fixed scripts (simulation_scripts.cpp) and the
// user who follows a session's prompts (simulation_prompted.h). Body frame and torso frame as
// simulated_user.h says; times in seconds.
#include "simulation_scripts.h"

namespace fa::sim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Arms hanging and in a T-pose, right arm, torso frame.
inline const Vec3 kArmDown = glm::normalize(Vec3(0.12, -1, 0.03));
inline const Vec3 kArmT = Vec3(1, 0, 0);

double smooth(double edge0, double edge1, double x);  // smoothstep
Vec3 blend(const Vec3& a, const Vec3& b, double w);    // normalised
Vec3 mirrored(const Vec3& v);                          // right arm to left
void setArms(SimBodyState& s, const Vec3& right, double flex);  // both arms, mirrored
// Quiet standing at time t: sway, arms hanging, feet planted.
SimBodyState standing(const SimulatedBody& body, const SimStyle& st, double t);
void place(SimBodyState& s, const SimPlacement& place);
// The trigger of the style's pressing hand held for 0.3 s from pressAt.
void trigger(SimBodyState& s, const SimStyle& st, double t, double pressAt);
// Arm circles from `start`, fading out towards `end`. reverseEvery > 0: the circles reverse
// every so many seconds and go on as long as asked; 0: once, halfway (the scripts).
void armCircles(SimBodyState& s, const SimStyle& st, double t, double start, double end, double reverseEvery = 0);
// Nods, turns and circles of the head; third > 0: each movement that long, over again.
void headExercise(SimBodyState& s, const SimStyle& st, double t, double start, double end, double third = 0);
// One leg swinging straight, on the other; third > 0: each swing that long, over again.
void legSwing(SimBodyState& s, const SimulatedBody& body, const SimStyle& st, double t, double start, double end,
              int side, double third = 0);
// From the calibration place to the walk-in spot between start and end.
void walk(SimBodyState& s, const SimulatedBody& body, const SimPlacement& p, double t, double start, double end);

}  // namespace fa::sim
