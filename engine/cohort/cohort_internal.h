#pragma once
// Inside the cohort: random numbers, the body's state, the skeleton, movements and artefacts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "cohort.h"

namespace fa::cohort::detail {

constexpr double kPi = 3.14159265358979323846;
inline double radians(double deg) { return deg * kPi / 180.0; }
inline double degrees(double rad) { return rad * 180.0 / kPi; }
inline double sideSign(int side) { return side == kLeft ? -1.0 : 1.0; }
inline double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
inline double smoothstep(double x) {
    const double s = clamp01(x);
    return s * s * (3.0 - 2.0 * s);
}

// Distributions done by hand so that a seed gives the same person on every standard library.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(mixSeed(seed)) {}
    double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    int integer(int lo, int hi) {  // inclusive
        return lo + int(uniform() * double(hi - lo + 1)) % (hi - lo + 1);
    }
    double normal() {  // Box-Muller
        const double u = std::max(uniform(), 1e-300);
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * uniform());
    }
    Vec3 unitVector() {
        const double z = uniform(-1.0, 1.0);
        const double a = uniform(0.0, 2.0 * kPi);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {r * std::cos(a), r * std::sin(a), z};
    }
    std::uint64_t bits() { return engine_(); }
    static std::uint64_t mixSeed(std::uint64_t x) {  // splitmix64
        x += 0x9e3779b97f4a7c15ull;
        x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
        x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
        return x ^ (x >> 31);
    }

private:
    std::mt19937_64 engine_;
};

inline Quat axisAngle(const Vec3& axis, double angle) { return glm::angleAxis(angle, axis); }
inline Quat yawRotation(double yaw) { return axisAngle(Vec3(0, 1, 0), yaw); }
// Shortest-path interpolation of unit quaternions.
Quat slerp(Quat a, Quat b, double w);

// The body's degrees of freedom at one instant; everything else follows from the Person.
struct ArmState {
    Quat upper{1, 0, 0, 0};  // chest frame, from the T-pose reference (arm out, palm down)
    double elbow = 0;        // flexion, radians
    Quat hand{1, 0, 0, 0};   // the hand's turn in the forearm frame
};
struct LegState {
    Vec3 ankle{0.0};         // stage space; the knee follows by two-bone IK
    Quat foot{1, 0, 0, 0};   // stage space
};
struct BodyState {
    Vec3 pelvis{0.0};              // midway between the hip joint centres, stage space
    Quat pelvisRotation{1, 0, 0, 0};
    Quat spine{1, 0, 0, 0};        // chest relative to the pelvis, about the lumbar pivot
    Quat head{1, 0, 0, 0};         // head relative to the chest, about the neck pivot
    std::array<ArmState, 2> arms{};
    std::array<LegState, 2> legs{};
};
BodyState blend(const BodyState& a, const BodyState& b, double w);

// Everything measurable at one instant: joints and the devices' true poses.
struct Skeleton {
    Joints joints;
    Vec3 lumbar{0.0};  // the chest's pivot
    Pose pelvis, hmd, root;
    std::array<Pose, 2> controllers, footTrackers;
};
extern const Vec3 kWristOffset;  // the cohort's controller model, grip frame
// During head rotations the chest turns this fraction of the head's turn about the lumbar
// pivot, the same way (movements.cpp): the head turns on the neck pivot and, a little, on the
// lumbar one.
extern const double kTorsoFollowsHead;
// The head's centre of rotation, which the paper calls the neck (§3.2.2: "the center of
// rotation of the head", fitted to the HMD's positions). A turn a about the neck pivot N with a
// turn k a about the lumbar pivot L, the same way, is to first order a turn (1 + k) a about
// (N + k L) / (1 + k), the point of the head that stays still while it turns (it moves at
// second order), where N moves with the chest: k = 0.01 puts it 0.4-0.7 cm below N. A sphere
// through the HMD's path finds the path's centre of curvature, about twice as far below N
// (calibration/README.md, "Why the neck is off").
Vec3 headRotationCentre(const Skeleton& sk);
Skeleton solveSkeleton(const Person& person, const Style& style, const BodyState& body);
// The shoulder joint centre's shift with the arm direction (chest frame, unit).
Vec3 girdleOffset(const Style& style, const Vec3& armDirection);

// Where the feet are planted and which way the person faces.
struct Stance {
    double x = 0, z = 0;  // floor point under the pelvis
    double yaw = 0;       // yaw 0 faces -Z, + turns toward -X
    std::array<LegState, 2> feet{};
};
Stance stanceAt(const Person& person, double x, double z, double yaw);
// The pelvis height that leaves each planted leg (mask) just short of straight.
double pelvisHeight(const Person& person, const Vec3& pelvisXZ, const Quat& pelvisRotation,
                    const std::array<Vec3, 2>& ankles, const std::array<bool, 2>& planted,
                    double slack);

enum class ActivityKind { Stand, TPose, ArmCircles, HeadRotations, LegSwing, Walk, Done };
struct Activity {
    ActivityKind kind = ActivityKind::Stand;
    int side = kLeft;   // LegSwing: the swinging leg
    Stance stance;      // where it happens (Walk: from here ...)
    Stance to;          // ... to here
    double duration = 0;  // 0: until the next one
    std::string name;
};
double walkDuration(const Stance& from, const Stance& to);
// The body doing `activity` tau seconds after it began, at recording time t.
BodyState perform(const Person& person, const Style& style, const Activity& activity,
                  double tau, double t);

// Artefacts on the devices' rows (artefacts.cpp).
class ArtefactModel {
public:
    ArtefactModel(const Style& style, std::uint64_t seed);
    // When a press happened: artefacts anchored to it start at its sample (plus their time).
    void notePress(ArtefactAnchor anchor, double time);
    // Once per sample, in order, before apply: starts the artefacts that are due. Random ones
    // that fall near a trigger press are skipped.
    void beginSample(int sampleIndex, double time, bool nearPress);
    // The reported pose of the part at this sample; false when its row is dropped.
    bool apply(BodyPart part, int sampleIndex, double time, Pose& pose);

private:
    struct Event {
        ArtefactKind kind;
        BodyPart part;
        double time;
        bool resolved;
        ArtefactAnchor anchor;
        int samples;
        Vec3 offset;
        bool random;
        int startIndex = -1;
        bool skipped = false;
    };
    struct Drift {
        std::array<Vec3, 2> amplitude;
        std::array<Vec3, 2> hz;
        std::array<Vec3, 2> phase;
    };
    const Event* activeAt(BodyPart part, int sampleIndex) const;
    Rng rng_;
    std::vector<Event> events_;
    std::array<Drift, kBodyPartCount> drift_{};
    std::array<double, kBodyPartCount> jitter_{};
    double orientationJitter_ = 0;
};

}  // namespace fa::cohort::detail
