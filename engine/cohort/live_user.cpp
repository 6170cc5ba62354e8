// A person following the session's prompts: reacts after reactionSeconds, eases from one
// movement into the next (never teleports), keeps exercising until the prompt changes, and
// presses the trigger in a T-pose, again every few seconds while the prompt stays.
#include <algorithm>
#include <cstdio>
#include <limits>

#include "cohort_internal.h"

namespace fa::cohort {

using namespace detail;

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

const char* activityName(const Activity& a) {
    switch (a.kind) {
        case ActivityKind::Stand: return "stand";
        case ActivityKind::TPose: return "tpose";
        case ActivityKind::ArmCircles: return "arm_circles";
        case ActivityKind::HeadRotations: return "head_rotations";
        case ActivityKind::LegSwing: return a.side == kLeft ? "leg_swing_left" : "leg_swing_right";
        case ActivityKind::Walk: return "walk";
        case ActivityKind::Done: return "done";
    }
    return "stand";
}

// Serial-like ids: a prefix and eight upper-case hex digits.
std::string serial(Rng& rng, const char* prefix) {
    char text[32];
    std::snprintf(text, sizeof text, "%s%08llX", prefix,
                  static_cast<unsigned long long>(rng.bits() & 0xffffffffull));
    return text;
}

}  // namespace

struct LiveUser::State {
    State(const Person& p, const Style& s, std::uint64_t seed)
        : person(p), style(s), rng(seed ^ 0x6c69766575736572ull), artefacts(s, seed) {}

    Person person;
    Style style;
    Rng rng;
    ArtefactModel artefacts;
    std::vector<RecordedDevice> devices;
    PerBodyPart<int> deviceOf{};
    std::array<BodyPart, kBodyPartCount> rowOrder{};
    double period = 1.0 / 90.0;
    int sampleIndex = 0;
    double nextTime = 0;

    Stance stance;
    Activity current;
    double start = 0;
    BodyState from;
    bool easing = false;
    std::vector<Activity> queue;

    Prompt prompt = Prompt::None;
    bool pending = false;
    Prompt pendingPrompt = Prompt::None;
    double pendingAt = 0;
    WalkinSpot spot;

    double nextPressAt = kNever, pressStart = -kNever, pressEnd = -kNever;
    bool lastTrigger = false;
    bool haveTPose = false, haveWalkin = false;
    Truth truth;
    Joints joints;
    PerBodyPart<Pose> truePoses{};
    std::vector<Phase> phases;

    // Told that the movement is too small (encourage), the person widens it by kWiden degrees
    // each time, easing into the new size over kWidenSeconds.
    static constexpr double kWiden = 8.0, kWidenSeconds = 1.5;
    double widenFrom = 0, widenTo = 0, widenStart = -kNever;

    double widening(double t) const {
        return widenFrom + (widenTo - widenFrom) * smoothstep((t - widenStart) / kWidenSeconds);
    }

    // The style as the person performs it at t: wider where they were told to widen.
    Style performed(double t) const {
        const double w = widening(t);
        if (w <= 0) return style;
        Style st = style;
        st.circleStartDeg = std::min(70.0, st.circleStartDeg + w);
        st.circleEndDeg = std::min(70.0, st.circleEndDeg + w);
        st.headAmplitudeDeg = std::min(50.0, st.headAmplitudeDeg + w);
        st.legForwardDeg = std::min(40.0, st.legForwardDeg + 0.5 * w);
        st.legBackDeg = std::min(35.0, st.legBackDeg + 0.5 * w);
        st.legSideDeg = std::min(30.0, st.legSideDeg + 0.5 * w);
        return st;
    }

    BodyState evaluate(double t) const {
        const BodyState target = perform(person, performed(t), current, t - start, t);
        if (!easing) return target;
        return blend(from, target, smoothstep((t - start) / person.easeSeconds));
    }

    void begin(Activity a, double t) {
        from = evaluate(t);
        easing = true;
        a.name = activityName(a);
        current = a;
        start = t;
        if (!phases.empty()) phases.back().end = t;
        phases.push_back({a.name, t, t + person.easeSeconds, kNever});
        if (a.kind == ActivityKind::TPose &&
            (prompt == Prompt::TPose || prompt == Prompt::WalkIn))
            nextPressAt = t + person.easeSeconds + rng.uniform(0.2, 0.45);
    }

    Activity activity(ActivityKind kind, int side = kLeft) const {
        Activity a;
        a.kind = kind;
        a.side = side;
        a.stance = stance;
        if (kind == ActivityKind::LegSwing) a.duration = person.easeSeconds + style.legSeconds;
        return a;
    }

    void startPrompt(Prompt p, double t) {
        prompt = p;
        nextPressAt = kNever;
        queue.clear();
        std::vector<Activity> plan;
        switch (p) {
            case Prompt::None: plan.push_back(activity(ActivityKind::Stand)); break;
            case Prompt::TPose: plan.push_back(activity(ActivityKind::TPose)); break;
            case Prompt::ArmCircles: plan.push_back(activity(ActivityKind::ArmCircles)); break;
            case Prompt::HeadRotations: plan.push_back(activity(ActivityKind::HeadRotations)); break;
            case Prompt::LegSwings: plan.push_back(activity(ActivityKind::LegSwing, kLeft)); break;
            case Prompt::Done: plan.push_back(activity(ActivityKind::Done)); break;
            case Prompt::WalkIn: {
                Activity w = activity(ActivityKind::Walk);
                w.to = stanceAt(person, spot.x, spot.z, radians(spot.yawDeg));
                w.duration = walkDuration(w.stance, w.to);
                plan.push_back(w);
                Activity tpose = activity(ActivityKind::TPose);
                tpose.stance = w.to;
                plan.push_back(tpose);
                break;
            }
        }
        // A walk under way is finished first: the feet are not left behind.
        if (current.kind == ActivityKind::Walk && current.duration > 0) {
            for (Activity& a : plan) a.stance = current.to;
            queue = plan;
            return;
        }
        begin(plan.front(), t);
        queue.assign(plan.begin() + 1, plan.end());
    }

    void advance(double t) {
        if (current.kind == ActivityKind::Walk) stance = current.to;
        if (!queue.empty()) {
            const Activity next = queue.front();
            queue.erase(queue.begin());
            begin(next, t);
            if (next.kind == ActivityKind::TPose && prompt == Prompt::WalkIn)
                nextPressAt = t + person.easeSeconds + rng.uniform(0.5, 1.0);
        } else if (current.kind == ActivityKind::LegSwing && prompt == Prompt::LegSwings) {
            begin(activity(ActivityKind::LegSwing, 1 - current.side), t);
        } else {
            current.duration = 0;  // stays, as it ends
        }
    }

    void captureTPose(const Skeleton& sk, double t) {
        truth.tposeTime = t;
        for (int part = 0; part < kBodyPartCount; ++part)
            truth.roles[part] = devices[deviceOf[part]].id;
        for (int side : {kLeft, kRight}) {
            truth.shoulderCentre[side] = sk.joints.shoulders[side];
            truth.armLength[side] = person.armLength(side);
            truth.hipInRoot[side] = inverseTransformPoint(sk.root, sk.joints.hips[side]);
        }
        truth.neckCentre = headRotationCentre(sk);
        truth.headCentreInHmd = inverseTransformPoint(sk.hmd, sk.joints.neck);
        truth.headCentreInHmd.y = 0.0;
        truth.eyeHeight = sk.hmd.position.y;
        haveTPose = true;
    }

    void captureWalkin(const Skeleton& sk, double t) {
        truth.walkinTime = t;
        truth.walkinSpot = spot;
        const Joints& j = sk.joints;
        truth.shoulders = j.shoulders;
        truth.elbows = j.elbows;
        truth.wrists = j.wrists;
        truth.hips = j.hips;
        truth.knees = j.knees;
        truth.ankles = j.ankles;
        haveWalkin = true;
    }
};

LiveUser::LiveUser(const Person& person, const Style& style, std::uint64_t seed)
    : state_(std::make_unique<State>(person, style, seed)) {
    State& s = *state_;
    static constexpr double kRates[] = {72.0, 80.0, 90.0, 120.0};
    const double rate = style.sampleRateHz > 0 ? style.sampleRateHz : kRates[s.rng.integer(0, 3)];
    s.period = 1.0 / rate;

    // Devices: serial-like ids, listed and reported in an order of their own.
    static constexpr DeviceKind kKinds[] = {DeviceKind::Hmd,        DeviceKind::Controller,
                                            DeviceKind::Controller, DeviceKind::Tracker,
                                            DeviceKind::Tracker,    DeviceKind::Tracker};
    std::array<int, kBodyPartCount> order{0, 1, 2, 3, 4, 5};
    for (int i = kBodyPartCount - 1; i > 0; --i) std::swap(order[i], order[s.rng.integer(0, i)]);
    s.devices.resize(kBodyPartCount);
    for (int part = 0; part < kBodyPartCount; ++part) {
        const DeviceKind kind = kKinds[part];
        std::string id;
        do {
            id = serial(s.rng, kind == DeviceKind::Hmd ? "HMD-" : "LHR-");
        } while (std::any_of(s.devices.begin(), s.devices.end(),
                             [&](const RecordedDevice& d) { return d.id == id; }));
        s.devices[order[part]] = {id, kind};
        s.deviceOf[part] = order[part];
    }
    for (int i = 0; i < kBodyPartCount; ++i) s.rowOrder[i] = static_cast<BodyPart>(i);
    for (int i = kBodyPartCount - 1; i > 0; --i)
        std::swap(s.rowOrder[i], s.rowOrder[s.rng.integer(0, i)]);

    s.stance = stanceAt(person, person.stageX, person.stageZ, radians(person.yawDeg));
    // The person's own pick for the walk-in, should the session not say.
    const double angle = s.rng.uniform(0.0, 2.0 * kPi), dist = s.rng.uniform(0.7, 1.5);
    s.spot = {person.stageX + dist * std::cos(angle), person.stageZ + dist * std::sin(angle),
              person.yawDeg};
    s.current = s.activity(ActivityKind::Stand);
    s.current.name = "stand";
    s.phases.push_back({"stand", 0.0, 0.0, kNever});
}

LiveUser::~LiveUser() = default;
LiveUser::LiveUser(LiveUser&&) noexcept = default;
LiveUser& LiveUser::operator=(LiveUser&&) noexcept = default;

const std::vector<RecordedDevice>& LiveUser::devices() const { return state_->devices; }
Vec3 LiveUser::wristOffset() const { return kWristOffset; }
double LiveUser::nextTime() const { return state_->nextTime; }
const Joints& LiveUser::joints() const { return state_->joints; }
const PerBodyPart<Pose>& LiveUser::truePoses() const { return state_->truePoses; }
const std::vector<Phase>& LiveUser::phases() const { return state_->phases; }
bool LiveUser::tposePressed() const { return state_->haveTPose; }
bool LiveUser::walkinPressed() const { return state_->haveWalkin; }
WalkinSpot LiveUser::walkinSpot() const { return state_->spot; }
void LiveUser::encourage(double time) {
    State& s = *state_;
    s.widenFrom = s.widening(time);
    s.widenTo = s.widenFrom + State::kWiden;
    s.widenStart = time;
}

void LiveUser::addHeadMove(HeadMove move, double time) {
    State& s = *state_;
    std::vector<HeadMove>& moves = s.style.headMoves;
    if (std::find(moves.begin(), moves.end(), move) != moves.end()) return encourage(time);
    // The head rotations begin anew with the move first, eased into from where the head is.
    const BodyState before = s.evaluate(time);
    moves.insert(moves.begin(), move);
    if (s.current.kind != ActivityKind::HeadRotations) return;
    s.begin(s.activity(ActivityKind::HeadRotations), time);
    s.from = before;
}

void LiveUser::placeWalkinAvatar(const WalkinSpot& spot) { state_->spot = spot; }

std::optional<Truth> LiveUser::truth() const {
    if (!state_->haveTPose || !state_->haveWalkin) return std::nullopt;
    return state_->truth;
}

void LiveUser::prompt(Prompt p, double time) {
    State& s = *state_;
    if (s.pending && s.pendingPrompt == p) return;
    if (s.prompt == p) {
        s.pending = false;  // back to what the person is doing anyway
        return;
    }
    s.pending = true;
    s.pendingPrompt = p;
    s.pendingAt = time + s.person.reactionSeconds;
}

Frame LiveUser::next() {
    State& s = *state_;
    const double t = s.nextTime;
    if (s.pending && t >= s.pendingAt) {
        s.pending = false;
        s.startPrompt(s.pendingPrompt, s.pendingAt);
    }
    while (s.current.duration > 0 && t >= s.start + s.current.duration)
        s.advance(s.start + s.current.duration);

    // The trigger: pressed in a settled T-pose, held a moment, retried while the prompt stays.
    if (t >= s.nextPressAt && s.current.kind == ActivityKind::TPose) {
        s.pressStart = t;
        s.pressEnd = t + s.rng.uniform(0.25, 0.4);
        s.nextPressAt = t + s.rng.uniform(3.0, 4.0);
    }
    const bool trigger = t >= s.pressStart && t < s.pressEnd;
    const Skeleton sk = solveSkeleton(s.person, s.style, s.evaluate(t));
    s.joints = sk.joints;
    if (trigger && !s.lastTrigger) {
        if (!s.haveTPose) {
            s.captureTPose(sk, t);
            s.artefacts.notePress(ArtefactAnchor::TPosePress, t);
        } else if (s.prompt == Prompt::WalkIn && !s.haveWalkin) {
            s.captureWalkin(sk, t);
            s.artefacts.notePress(ArtefactAnchor::WalkinPress, t);
        }
    }
    s.lastTrigger = trigger;
    const bool nearPress = (t >= s.nextPressAt - 0.6) || (t >= s.pressStart - 0.6 && t <= s.pressEnd + 0.3);
    s.artefacts.beginSample(s.sampleIndex, t, nearPress);

    Frame frame;
    frame.time = t;
    for (BodyPart part : s.rowOrder) {
        Pose pose;
        switch (part) {
            case BodyPart::Head: pose = sk.hmd; break;
            case BodyPart::LeftHand: pose = sk.controllers[kLeft]; break;
            case BodyPart::RightHand: pose = sk.controllers[kRight]; break;
            case BodyPart::Root: pose = sk.root; break;
            case BodyPart::LeftFoot: pose = sk.footTrackers[kLeft]; break;
            case BodyPart::RightFoot: pose = sk.footTrackers[kRight]; break;
        }
        s.truePoses[index(part)] = pose;
        if (!s.artefacts.apply(part, s.sampleIndex, t, pose)) continue;
        const bool hand = part == BodyPart::LeftHand || part == BodyPart::RightHand;
        frame.samples.push_back({s.deviceOf[index(part)], pose, hand && trigger});
    }
    ++s.sampleIndex;
    const double jitter = s.rng.uniform(-1.0, 1.0) * std::clamp(s.style.timingJitter, 0.0, 0.45);
    s.nextTime = (double(s.sampleIndex) + jitter) * s.period;
    return frame;
}

Recording LiveUser::recordingHeader() const {
    const State& s = *state_;
    Recording r;
    r.wristOffset = kWristOffset;
    r.walkinSpot = s.spot;
    r.devices = s.devices;
    char text[160];
    r.metadata.push_back({"source", "fitted-avatars cohort, style " + s.style.name +
                                        ", person " + std::to_string(s.person.seed)});
    std::snprintf(text, sizeof text, "%.6f,%.6f,%.6f", kWristOffset.x, kWristOffset.y,
                  kWristOffset.z);
    r.metadata.push_back({"wrist_offset", text});
    std::snprintf(text, sizeof text, "%.6f,%.6f,%.4f", s.spot.x, s.spot.z, s.spot.yawDeg);
    r.metadata.push_back({"walkin_spot", text});
    return r;
}

}  // namespace fa::cohort
