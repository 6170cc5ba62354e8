#include "simulation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <optional>

namespace fa {
namespace {

// Seeds for the parts of a simulation that must agree across scripts (the person, the place,
// the devices) and for those that must not (the noise, this performance's style).
std::uint64_t mix(std::uint64_t seed, std::uint64_t salt) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (salt + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

std::string serial(std::mt19937_64& rng) {
    char text[16];
    std::snprintf(text, sizeof text, "LHR-%08llX", static_cast<unsigned long long>(rng() & 0xFFFFFFFFull));
    return text;
}

SimPlacement randomPlacement(std::mt19937_64& rng) {
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    SimPlacement p;
    p.origin = Vec3(uniform(-1.5, 1.5), 0, uniform(-1.5, 1.5));
    p.yaw = uniform(-std::numbers::pi, std::numbers::pi);
    // The avatar waits beside the user, facing the mirror as they do.
    const Vec3 beside(uniform(0.6, 1.0) * (rng() % 2 ? 1 : -1), 0, uniform(-0.4, 0.2));
    p.walkinSpot = p.origin + yawRotation(p.yaw) * beside;
    p.walkinYaw = p.yaw + uniform(-0.2, 0.2);
    p.walkinMisalignment = Vec3(uniform(-0.01, 0.01), 0, uniform(-0.01, 0.01));
    return p;
}

Pose withNoise(const Pose& pose, std::mt19937_64& rng, const SimulationOptions& o) {
    std::normal_distribution<double> position(0.0, o.jitterMetres), angle(0.0, o.jitterRadians);
    Pose noisy = pose;
    noisy.position += Vec3(position(rng), position(rng), position(rng));
    const Vec3 axis(angle(rng), angle(rng), angle(rng));
    const double a = glm::length(axis);
    if (a > 0) noisy.rotation = glm::normalize(glm::angleAxis(a, axis / a) * pose.rotation);
    return noisy;
}

void fillTruth(CalibrationTruth& truth, const SimulatedBody& body, double t, const SimJoints& joints,
               const SimDevices& devices) {
    truth.tposeTime = t;
    truth.tposeJoints = joints;
    truth.neckCentre = joints.head;
    const Vec3 pivotInHmd = inverseTransformPoint(devices.hmd, joints.head);
    truth.headCentreInHmd = Vec3(pivotInHmd.x, 0, pivotInHmd.z);
    for (int side = 0; side < 2; ++side) truth.hipInRoot[side] = inverseTransformPoint(devices.root, joints.upperLeg[side]);
    truth.armLength = {body.armLengthLeft, body.armLengthRight};
    truth.eyeHeight = devices.hmd.position.y;  // the eyes at that instant, before jitter
}

const DeviceKind kKinds[kBodyPartCount] = {DeviceKind::Hmd,     DeviceKind::Controller, DeviceKind::Controller,
                                           DeviceKind::Tracker, DeviceKind::Tracker,    DeviceKind::Tracker};

bool inOutage(const SimulationOptions& o, int part, double t) {
    for (const SimOutage& out : o.outages)
        if (index(out.part) == part && t >= out.start && t < out.start + out.seconds) return true;
    return false;
}

// One device's sample at `t`, or none. Tracking drops out now and then, for 1 to 5 samples, but
// never around a trigger edge (`nearEdge`): a press right after a dropout would not count
// (session-flow.md), and a person presses again. The options' scheduled outages come on top.
// `dropping` is that device's samples still to drop. The one rule for `simulate` and the live
// stream, drawing from `rng` in the same order for both.
std::optional<DeviceSample> sampleOrDropout(int device, int part, const std::pair<Pose, bool>& pose, double t,
                                            bool nearEdge, int& dropping, std::mt19937_64& rng,
                                            const SimulationOptions& o) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (dropping == 0 && !nearEdge && unit(rng) < o.dropProbability) dropping = 1 + static_cast<int>(rng() % 5);
    if (dropping > 0 && !nearEdge) {
        --dropping;
        return std::nullopt;
    }
    dropping = 0;
    if (inOutage(o, part, t)) return std::nullopt;
    return DeviceSample{device, withNoise(pose.first, rng, o), pose.second};
}

// Each body part's device at one instant, in BodyPart order, with whether its trigger is held
// (only the controllers have one): what sampleOrDropout takes, for `simulate` and the stream.
PerBodyPart<std::pair<Pose, bool>> devicePoses(const SimDevices& devices, const SimBodyState& state) {
    return {{
        {devices.hmd, false},
        {devices.controller[0], state.trigger[0]},
        {devices.controller[1], state.trigger[1]},
        {devices.root, false},
        {devices.foot[0], false},
        {devices.foot[1], false},
    }};
}

// The side (0 left, 1 right) of the controller held in this body part, or -1 for a part with no
// trigger.
int triggerSide(int part) {
    if (part == index(BodyPart::LeftHand)) return 0;
    if (part == index(BodyPart::RightHand)) return 1;
    return -1;
}

// What a recording says of the simulated user after its source line (recording-v1.md's
// metadata: the wrist offset, the walk-in spot) and its devices in the order their first rows
// appear; `out_deviceOfPart` numbers each body part's device by that order.
void describeUserAndDevices(Recording& rec, const SimulatedBody& body, const SimPlacement& placement,
                            const PerBodyPart<std::string>& ids, const std::vector<int>& rowOrder,
                            std::vector<int>& out_deviceOfPart) {
    char value[96];
    std::snprintf(value, sizeof value, "%.17g,%.17g,%.17g", body.wristOffset.x, body.wristOffset.y, body.wristOffset.z);
    rec.metadata.push_back({"wrist_offset", value});
    rec.wristOffset = body.wristOffset;
    const double walkinYawDeg = placement.walkinYaw * 180.0 / std::numbers::pi;
    std::snprintf(value, sizeof value, "%.17g,%.17g,%.17g", placement.walkinSpot.x, placement.walkinSpot.z, walkinYawDeg);
    rec.metadata.push_back({"walkin_spot", value});
    rec.walkinSpot = {placement.walkinSpot.x, placement.walkinSpot.z, walkinYawDeg};
    out_deviceOfPart.assign(kBodyPartCount, 0);
    for (int i = 0; i < kBodyPartCount; ++i) {
        out_deviceOfPart[rowOrder[i]] = i;
        rec.devices.push_back({ids[rowOrder[i]], kKinds[rowOrder[i]]});
    }
}

// The six devices' frame at `t`, rows in the recording's order (`rowOrder`, devices numbered
// by `deviceOfPart`): each part's sample or its dropout by sampleOrDropout, a hand's kept off
// its trigger's edges where `nearEdge(side)` says one is near. Draws from `rng` part by part in
// row order, the same for `simulate` and the live stream.
template <typename NearEdge>
Frame sampleDevices(double t, const PerBodyPart<std::pair<Pose, bool>>& poses, const std::vector<int>& rowOrder,
                    const std::vector<int>& deviceOfPart, std::array<int, kBodyPartCount>& dropping,
                    std::mt19937_64& rng, const SimulationOptions& o, NearEdge nearEdge) {
    Frame frame;
    frame.time = t;
    for (int i = 0; i < kBodyPartCount; ++i) {
        const int part = rowOrder[i];
        const int side = triggerSide(part);
        const bool edge = side >= 0 && nearEdge(side);
        if (auto sample = sampleOrDropout(deviceOfPart[part], part, poses[part], t, edge, dropping[part], rng, o))
            frame.samples.push_back(*sample);
    }
    return frame;
}

}  // namespace

SimulatedDeviceStream::SimulatedDeviceStream(const SimulatedBody& body, std::uint64_t seed, const SimulationOptions& o)
    : body_(body), options_(o), rng_(mix(seed, 100 + static_cast<int>(SimScript::Calibration))) {
    // The person, the place and the devices exactly as `simulate` draws them for this seed.
    std::mt19937_64 personRng(mix(seed, 1));
    placement_ = randomPlacement(personRng);
    if (o.walkinMisalignment) placement_.walkinMisalignment = *o.walkinMisalignment;
    for (std::string& id : ids_) id = serial(personRng);
    rowOrder_.resize(kBodyPartCount);
    std::iota(rowOrder_.begin(), rowOrder_.end(), 0);
    std::shuffle(rowOrder_.begin(), rowOrder_.end(), personRng);
    style_ = randomStyle(rng_);

    recording_.metadata.push_back({"source", "fitted-avatars session: the simulated user following the prompts, seed " +
                                                 std::to_string(seed)});
    describeUserAndDevices(recording_, body, placement_, ids_, rowOrder_, deviceOfPart_);
}

double SimulatedDeviceStream::nextTime() {
    if (time_ < 0) return time_ = 0;
    std::normal_distribution<double> dtJitter(0.0, 0.0006);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double dt = std::clamp(1.0 / options_.rate + dtJitter(rng_), 0.008, 0.014);
    if (unit(rng_) < 0.004) dt += 1.0 / options_.rate;
    return time_ += dt;
}

Frame SimulatedDeviceStream::frame(double t, const SimBodyState& state, SimJoints& out_joints) {
    SimDevices devices;
    solveSimulatedBody(body_, state, out_joints, devices);
    if (!truth_ && (state.trigger[0] || state.trigger[1])) {
        truth_.emplace();
        truth_->roles = ids_;
        fillTruth(*truth_, body_, t, out_joints, devices);
    }
    for (int side = 0; side < 2; ++side)
        if (state.trigger[side] != lastTrigger_[side]) {
            lastTrigger_[side] = state.trigger[side];
            lastEdge_[side] = t;
        }
    // The random dropouts as `simulate` makes them, kept off a held trigger and the moments
    // around its edges (the future is unknown here, so while held and for 0.3 s after).
    return sampleDevices(t, devicePoses(devices, state), rowOrder_, deviceOfPart_, dropping_, rng_, options_,
                         [&](int side) { return state.trigger[side] || t - lastEdge_[side] < 0.3; });
}

Simulation simulate(SimScript script, const SimulatedBody& body, std::uint64_t seed, const SimulationOptions& o) {
    std::mt19937_64 personRng(mix(seed, 1));
    SimPlacement placement = randomPlacement(personRng);
    if (o.walkinMisalignment) placement.walkinMisalignment = *o.walkinMisalignment;
    // Device ids, and the order in which their rows appear, say nothing about roles.
    PerBodyPart<std::string> ids;
    for (std::string& id : ids) id = serial(personRng);
    std::vector<int> rowOrder(kBodyPartCount);
    std::iota(rowOrder.begin(), rowOrder.end(), 0);
    std::shuffle(rowOrder.begin(), rowOrder.end(), personRng);

    std::mt19937_64 rng(mix(seed, 100 + static_cast<int>(script)));
    const SimStyle style = randomStyle(rng);

    Simulation sim;
    Recording& rec = sim.recording;
    rec.metadata.push_back({"source", std::string("fitted-avatars simulate ") + simScriptName(script) +
                                          " --seed " + std::to_string(seed)});
    std::vector<int> deviceOfPart;
    describeUserAndDevices(rec, body, placement, ids, rowOrder, deviceOfPart);
    sim.calibration.roles = ids;

    // Uneven sample times: jitter, and now and then a missed frame.
    std::vector<double> times;
    std::normal_distribution<double> dtJitter(0.0, 0.0006);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double t = 0; t <= scriptDuration(script);) {
        times.push_back(t);
        double dt = 1.0 / o.rate + dtJitter(rng);
        dt = std::clamp(dt, 0.008, 0.014);
        if (unit(rng) < 0.004) dt += 1.0 / o.rate;
        t += dt;
    }

    std::vector<SimBodyState> states;
    states.reserve(times.size());
    for (double t : times) states.push_back(scriptState(script, body, style, placement, t));
    // Trigger edges of each hand, to keep dropouts away from them.
    std::array<std::vector<double>, 2> edges;
    for (size_t k = 1; k < states.size(); ++k)
        for (int side = 0; side < 2; ++side)
            if (states[k].trigger[side] != states[k - 1].trigger[side]) edges[side].push_back(times[k]);
    auto nearTriggerEdge = [&](int side, double t) {
        for (double e : edges[side])
            if (std::abs(t - e) < 0.15) return true;
        return false;
    };

    std::array<int, kBodyPartCount> dropping{};
    bool tposeSeen = false;
    for (size_t k = 0; k < times.size(); ++k) {
        const double t = times[k];
        const SimBodyState& state = states[k];
        SimJoints joints;
        SimDevices devices;
        solveSimulatedBody(body, state, joints, devices);
        sim.truth.push_back({t, joints});

        // The first press: what calibration should find at step 1.
        if (!tposeSeen && (state.trigger[0] || state.trigger[1])) {
            tposeSeen = true;
            fillTruth(sim.calibration, body, t, joints, devices);
        }

        // Tracking drops out now and then, but not around a trigger edge: a press right after a
        // dropout would not count (session-flow.md), and a person presses again.
        Frame frame = sampleDevices(t, devicePoses(devices, state), rowOrder, deviceOfPart, dropping, rng, o,
                                    [&](int side) { return nearTriggerEdge(side, t); });
        if (!frame.samples.empty()) rec.frames.push_back(std::move(frame));
    }
    return sim;
}

std::string formatTruthJoints(const std::vector<SimTruthFrame>& truth) {
    std::string out = "time,joint,x,y,z\n";
    char buffer[64];
    auto number = [&](double v) {
        auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
        out.append(buffer, end);
    };
    auto row = [&](double t, const char* name, const Vec3& p) {
        number(t);
        out += ',';
        out += name;
        for (int i = 0; i < 3; ++i) {
            out += ',';
            number(p[i]);
        }
        out += '\n';
    };
    for (const SimTruthFrame& f : truth) {
        const SimJoints& j = f.joints;
        row(f.time, "hips", j.hips);
        row(f.time, "spine", j.spine);
        row(f.time, "chest", j.chest);
        row(f.time, "upperChest", j.upperChest);
        row(f.time, "neck", j.neck);
        row(f.time, "head", j.head);
        const char* sides[2] = {"left", "right"};
        for (int s = 0; s < 2; ++s) {
            const std::string p = sides[s];
            row(f.time, (p + "Shoulder").c_str(), j.shoulder[s]);
            row(f.time, (p + "UpperArm").c_str(), j.upperArm[s]);
            row(f.time, (p + "LowerArm").c_str(), j.lowerArm[s]);
            row(f.time, (p + "Hand").c_str(), j.hand[s]);
            row(f.time, (p + "UpperLeg").c_str(), j.upperLeg[s]);
            row(f.time, (p + "LowerLeg").c_str(), j.lowerLeg[s]);
            row(f.time, (p + "Foot").c_str(), j.foot[s]);
            row(f.time, (p + "Toes").c_str(), j.toes[s]);
        }
    }
    return out;
}

}  // namespace fa
