#pragma once
// The cohort: a second family of simulated people, written independently of the first
// simulator (engine/simulation*), so that constants tuned on one can be tested on the other.
// A person (drawn from a seed) with a kinematic skeleton performs the calibration exercises of
// Ponton et al. 2023 (§3.1 T-pose, §3.2.1 arm circles, §3.2.2 head rotations, leg swings for
// 2c, §3.4 walk-in) in a style, either on a fixed script (record) or following a session's
// prompts (LiveUser), and the tracked devices report it with artefacts. Stage space as in
// OpenXR (recording-v1.md): right-handed, +Y up, floor at y = 0, metres, seconds, radians
// unless a name says otherwise. See README.md for the truth definitions.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pose.h"
#include "profile.h"
#include "recording.h"

namespace fa::cohort {

constexpr int kLeft = 0;   // index of the left side in every two-sided array
constexpr int kRight = 1;

// One person's body, devices' placement and habits. Lengths in metres.
struct Person {
    std::uint64_t seed = 0;
    double eyeHeight = 1.6;   // HMD view centre above the floor, standing upright, looking level
    double stature = 1.7;     // floor to the top of the head
    // Legs. The pelvis frame has its origin midway between the hip joint centres, -Z forward.
    double hipWidth = 0.17;        // between the hip joint centres
    double thighLength = 0.42;     // hip joint centre to knee joint centre
    double shankLength = 0.40;     // knee to ankle joint centre
    double ankleHeight = 0.07;     // ankle joint centre above the floor, foot flat
    double stanceWidth = 0.22;     // between the ankles, standing
    double ankleBehindHip = 0.01;  // ankles behind the hip joint centres, standing
    double toeOutDeg = 8;          // each foot turned outward
    // Torso. The chest frame pivots at the lumbar point spineBase above the pelvis origin.
    double spineBase = 0.1;
    double standingHipHeight = 0.9;   // hip joint centres above the floor, standing (knees near straight)
    Vec3 rightShoulderInChest{0.18, 0.4, 0.0};  // joint centre, girdle at rest; the left is mirrored
    Vec3 neckInChest{0.0, 0.5, 0.03};           // the head-neck centre of rotation (neck pivot)
    double neckBelowEyes = 0.11;     // the view centre is above ...
    double neckBehindEyes = 0.08;    // ... and in front of the neck pivot, head upright
    double headPitchDeg = 0;         // the head's rest pitch (+ looks up)
    // Arms, shoulder joint centre to elbow to wrist point.
    std::array<double, 2> upperArm{0.3, 0.3};
    std::array<double, 2> forearm{0.25, 0.25};
    // Devices on the body.
    Quat hmdOnHead{1, 0, 0, 0};        // the HMD's tilt on the face
    double hmdLateral = 0;             // view centre to the right of the head's midline
    Vec3 rootTrackerInPelvis{0.0, 0.08, 0.12};  // on the lower back (+Z is behind)
    Quat rootTrackerRotation{1, 0, 0, 0};       // in the pelvis frame
    std::array<Vec3, 2> footTrackerInFoot{};    // foot frame: ankle origin, -Z to the toes, +Y up
    std::array<Quat, 2> footTrackerRotation{Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};
    std::array<Quat, 2> gripInHand{Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};  // how the controller is held
    // Habits.
    double tposeElevationDeg = 0;  // arms above level in the T-pose
    double tposeForwardDeg = 0;    // arms forward of the frontal plane in the T-pose
    double tposeElbowDeg = 0;      // elbows' bend in the T-pose
    double swayMm = 4;             // standing sway amplitude
    std::array<double, 2> swayHz{0.15, 0.35};
    std::array<double, 4> swayPhase{};
    double reactionSeconds = 0.7;  // from a prompt to the first movement
    double easeSeconds = 1.0;      // easing from one movement into the next
    // Where the person stands when the session starts.
    double stageX = 0, stageZ = 0, yawDeg = 0;  // yaw 0 faces -Z, + turns toward -X

    double armLength(int side) const { return upperArm[side] + forearm[side]; }
    double legLength() const { return thighLength + shankLength; }
    std::string describe() const;
};

// Any seed gives a valid person; the seeds are mixed, so neighbours are unrelated.
Person drawPerson(std::uint64_t seed);

// Seeds to draw people from so that tuning and testing never share a person:
// tuning [1'000'000, 2'000'000), testing [2'000'000, 3'000'000).
constexpr std::uint64_t kTuningSeedBegin = 1'000'000;
constexpr std::uint64_t kTestingSeedBegin = 2'000'000;
constexpr std::uint64_t kSeedsPerHalf = 1'000'000;

// How the shoulder joint centre follows the arm's direction (scapulohumeral rhythm).
enum class GirdleMotion {
    Rises,            // up only, with the arm raised
    RisesAndForward,  // up with the arm raised, forward with the arm forward
    Still,            // barely moves (under 2 mm)
};
const char* girdleMotionName(GirdleMotion motion);

enum class HeadMove { Nod, Shake, Tilt, Circle };
const char* headMoveName(HeadMove move);

enum class ArtefactKind { Jump, Dropout };
enum class ArtefactAnchor { Time, TPosePress, WalkinPress };

// A tracking artefact on one device. A jump moves the reported position by jumpMetres for
// `samples` samples, then it returns (a Lighthouse reflection); a dropout removes the device's
// rows for `samples` samples.
struct Artefact {
    ArtefactKind kind = ArtefactKind::Jump;
    BodyPart part = BodyPart::RightHand;
    ArtefactAnchor anchor = ArtefactAnchor::Time;
    double time = 0;   // Time: seconds into the recording; a press: seconds after its sample (>= 0)
    int samples = 1;   // starting at the first sample at or after the time
    double jumpMetres = 0.1;
    Vec3 direction{0.0};  // unit; zero: drawn from the take's seed
    std::string describe() const;
};

struct Style {
    std::string name;
    // §3.2.1 arm circles, both arms together, on a cone around the sideways T-pose direction.
    double circleSeconds = 20;
    double circleHz = 0.5;
    bool circleForward = true;     // over the top toward the front
    double circleStartDeg = 35;    // cone half-angle at the start ...
    double circleEndDeg = 35;      // ... and after circleSeconds (growing when larger)
    double elbowBendDeg = 0;       // during the circles
    GirdleMotion girdle = GirdleMotion::Rises;
    double girdleRise = 0.01;      // shoulder centre's rise with the arm straight up
    double girdleForward = 0;      // its forward shift with the arm straight forward
    // §3.2.2 head rotations around the neck pivot, in equal parts of headSeconds.
    double headSeconds = 14;
    double headAmplitudeDeg = 15;
    double headHz = 0.4;
    std::vector<HeadMove> headMoves{HeadMove::Nod, HeadMove::Shake, HeadMove::Tilt,
                                    HeadMove::Circle};
    // 2c leg swings, straight leg, hands on the hips, left then right.
    double legSeconds = 4;         // per leg
    double legHz = 0.7;
    double legForwardDeg = 28;
    double legBackDeg = 28;
    double legSideDeg = 20;        // abduction, 0 to this, outward only
    bool legCircles = false;
    double standingSway = 0.008;   // pelvis sway on the standing leg
    // Tracking.
    double sampleRateHz = 0;       // 0: drawn from the take's seed in 72-120
    double timingJitter = 0.1;     // sample time jitter, fraction of a period
    double jitterMm = 0.3;         // position noise, per axis
    double orientationJitterDeg = 0.05;
    double driftMm = 2;            // slow drift amplitude per axis, per device
    double jumpsPerMinute = 0;     // random jumps (never near a trigger press)
    double dropoutsPerMinute = 0;  // random dropouts (never near a trigger press)
    std::vector<Artefact> artefacts;  // scheduled explicitly
    std::string describe() const;
};

// Two halves of styles that cover the same kinds of movement with different parameters:
// tune on one, test on the other (README.md).
enum class Half { Tuning, Testing };
const std::vector<Style>& styles(Half half);
// Where a half's seeds begin, and the seed of person `n` of the half's style `k` as the accuracy
// tools draw them (cohort-accuracy, cohort-shoulder-split, cohort-neck-split; cohort-exercise-time
// takes its own, 500 000 further on).
constexpr std::uint64_t firstSeedOf(Half half) { return half == Half::Tuning ? kTuningSeedBegin : kTestingSeedBegin; }
constexpr std::uint64_t personSeed(Half half, std::size_t k, int n) {
    return firstSeedOf(half) + k * 1000 + static_cast<std::uint64_t>(n);
}
// "report": T-pose, 20 s growing circles, 14 s head rotations, 4 s leg swings a leg, walk-in.
Style reportStyle();
std::optional<Style> findStyle(std::string_view name);  // in either half, or "report"

// Joint centres in stage space at one instant.
struct Joints {
    std::array<Vec3, 2> shoulders{}, elbows{}, wrists{}, hips{}, knees{}, ankles{};
    Vec3 neck{0.0};    // the neck pivot
    Vec3 pelvis{0.0};  // midway between the hips
    // The shoulder joint centres where the chest would carry them with the girdle at rest:
    // shoulders minus the girdle's own shift, the trunk's motion alone (diagnostics).
    std::array<Vec3, 2> shouldersAtRest{};
};

// What a perfect calibration would measure (session-flow.md "Ground truth").
struct Truth {
    double tposeTime = 0;               // step 1's press, seconds
    PerBodyPart<std::string> roles;     // device ids by body part
    std::array<Vec3, 2> shoulderCentre{};  // at the T-pose press
    std::array<double, 2> armLength{};  // shoulder centre to wrist point, arm straight
    // At the T-pose press: the head's centre of rotation, which the paper calls the neck
    // (§3.2.2), a little below the neck pivot since the chest follows the head (README.md).
    Vec3 neckCentre{0.0};
    Vec3 headCentreInHmd{0.0};          // the neck pivot in the HMD's frame, y set to 0
    std::array<Vec3, 2> hipInRoot{};    // hip joint centres in the root tracker's frame
    double eyeHeight = 0;               // the HMD's y at the T-pose press
    double walkinTime = 0;              // the walk-in press
    WalkinSpot walkinSpot;
    // At the walk-in press, stage space.
    std::array<Vec3, 2> shoulders{}, elbows{}, wrists{}, hips{}, knees{}, ankles{};
    std::string describe() const;
};

// A named stretch of the take: `settled` is when the easing into it ended.
struct Phase {
    std::string name;
    double start = 0;
    double settled = 0;
    double end = 0;
};

struct Take {
    Recording recording;
    Truth truth;
    std::vector<Phase> phases;
};

// Fixed script: stand, T-pose and press at ~2 s, arm circles, arms down, head rotations, leg
// swings left then right, a walk to the walk-in spot, T-pose and press there.
Take record(const Person& person, const Style& style, std::uint64_t seed);
// The same, telling `onSample` after every sample the true joints and every device's true pose
// (before jitter, drift, jumps and dropouts), by body part: for diagnostics that split a
// calibration's error into what each part of the body and of the tracking contributes.
using SampleObserver = std::function<void(double time, const Joints& joints, const PerBodyPart<Pose>& devices)>;
Take record(const Person& person, const Style& style, std::uint64_t seed, const SampleObserver& onSample);

// What the session shows.
enum class Prompt { None, TPose, ArmCircles, HeadRotations, LegSwings, WalkIn, Done };

// A person following the session's prompts, one sample at a time.
class LiveUser {
public:
    LiveUser(const Person& person, const Style& style, std::uint64_t seed);
    ~LiveUser();
    LiveUser(LiveUser&&) noexcept;
    LiveUser& operator=(LiveUser&&) noexcept;

    const std::vector<RecordedDevice>& devices() const;
    Vec3 wristOffset() const;  // the wrist point in the controller's grip frame
    // Metadata and devices of the recording these frames belong to, without frames.
    Recording recordingHeader() const;

    // The session shows p from `time` on; the person reacts reactionSeconds later.
    void prompt(Prompt p, double time);
    // Where the session placed the walk-in avatar; without it the person picks a spot.
    void placeWalkinAvatar(const WalkinSpot& spot);
    // The session tells the person the movement is too small (`circle wider`, `turn the head
    // wider`, `swing the leg further`): from `time` on they widen what they do by 8 degrees
    // (legs 4), easing into it over 1.5 s, as a person who reads the prompt does; again each
    // time they are told. A fixed script (record) is never told.
    void encourage(double time);
    // The session names a head movement that the person's rotations lack (`nod the head more`,
    // `turn the head more from side to side`): from `time` on they add it to the moves they
    // cycle through, easing into the rotations anew, as a person who reads the prompt does. One
    // who makes it already makes it wider (encourage).
    void addHeadMove(HeadMove move, double time);
    WalkinSpot walkinSpot() const;

    double nextTime() const;  // the time of the next sample
    Frame next();             // the devices' rows at nextTime(); dropped devices have none

    const Joints& joints() const;  // true joints at the last sample
    const PerBodyPart<Pose>& truePoses() const;  // the devices' true poses at the last sample, by body part
    const std::vector<Phase>& phases() const;
    bool tposePressed() const;
    bool walkinPressed() const;
    std::optional<Truth> truth() const;  // once both presses happened

    struct State;

private:
    std::unique_ptr<State> state_;
};

}  // namespace fa::cohort
