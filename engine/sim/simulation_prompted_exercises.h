#pragma once
// The simulated user of the embodiment exercises (§4.2.2), after calibration: it moves freely
// in front of the mirror, then does what the exercises ask of one hand at a time: put its palm
// on a point of its own body (the touch prompts, "touch your left knee with your right hand")
// or on a point in the room with the trigger held or not (the basketball game). It reaches
// with the body it has (simulated_user.h): the palm travels at a hand's speed, the torso bends
// and the knees give when the point is too low for the arm, and it turns and steps toward a
// point out of reach. What to reach for comes from outside, as the session's prompts drive
// the PromptedSimUser: the app's exercise logic says it, this file only moves the body.
#include <array>
#include <optional>

#include "humanoid.h"
#include "simulation_scripts.h"

namespace fa {

// The point of a body that touches: 8 cm ahead of the wrist along the forearm (the hand held
// straight, as the controller's grip holds it), as touch_prompts.h takes the avatar's palm.
Vec3 simPalm(const SimJoints& joints, int side);

// The joint of the simulated body that begins `bone` (JOINTS.csv's naming); nullopt for a bone
// the simulated body does not have (fingers, eyes, toes' ends).
std::optional<Vec3> simJoint(const SimJoints& joints, HumanBone bone);

// Where the walk-in left the user of `calibration`'s placement: on the walk-in spot, as far
// off it as they stood, facing as the spot does. The home of the exercises after calibration.
SimPlacement homeAfterWalkin(const SimPlacement& calibration);

class ExercisingSimUser {
public:
    // `home`: where it stands (origin and yaw; the walk-in spot once calibrated).
    ExercisingSimUser(const SimulatedBody& body, const SimStyle& style, const SimPlacement& home);

    // The free script's movement (stepping about, reaching, looking around) from `start` for
    // `seconds`, eased in and out of quiet standing over a second and a half at each end.
    void moveFreely(double start, double seconds);
    // The palm of `side` (0 left, 1 right) on its own body at `target`: on the joint's surface
    // toward the reaching shoulder. The other hand keeps what it was doing.
    void touch(int side, HumanBone target);
    // The palm of `side` at `point` (stage space), the trigger held or not.
    void reach(int side, const Vec3& point, bool trigger);
    void rest(int side);  // that hand back down, trigger up

    // The body at `t` (seconds, non-decreasing): integrates the reach since the last call.
    SimBodyState stateAt(double t);
    // Where the palm of `side` is heading now (stage space), nullopt while it hangs.
    const std::optional<Vec3>& palmTarget(int side) const { return palm_[side]; }

    static constexpr double kPalmSpeed = 1.1;      // m/s, a reach's cruising speed
    static constexpr double kSurfaceOffset = 0.04;  // m, a joint's centre to the skin the palm rests on

private:
    struct Goal {
        enum class Kind { None, Body, Point } kind = Kind::None;
        HumanBone bone = HumanBone::Hips;
        Vec3 point{0.0};
        bool trigger = false;
    };
    // Standing (or moving freely) at `t`, turned, stepped and bent by the current amounts.
    SimBodyState posture(double t, double bend, const Vec3& step, double turn) const;
    Vec3 goalPoint(int side, const SimJoints& joints) const;
    // The least bend (0..1) at which the goal's wrist is within the arm's reach.
    double bendFor(int side, double t, const Vec3& step, double turn) const;

    SimulatedBody body_;
    SimStyle style_;
    SimPlacement home_;
    double freeStart_ = 0, freeSeconds_ = 0;
    std::array<Goal, 2> goal_{};
    std::array<std::optional<Vec3>, 2> palm_{};     // stage space, where each palm is taken
    std::array<Vec3, 2> forearm_{Vec3(0, -1, 0), Vec3(0, -1, 0)};  // last solve's, stage space
    double bend_ = 0, turn_ = 0;  // 0..1; radians from home's yaw
    Vec3 step_{0.0};              // stage space, from home's origin
    std::optional<double> last_;
};

}  // namespace fa
