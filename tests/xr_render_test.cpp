// `fitted-avatars session --xr` rendered: the renderer drawing each eye into the simulator
// runtime's swapchains through XR_KHR_vulkan_enable2, through the real loader with the core
// validation layer and the Vulkan validation layer on (any message fails). The eye images the
// runtime was handed (FITTED_AVATARS_SIM_FRAMES) are checked against the scene's own geometry:
// the fitted avatar's torso, posed from the recording's devices and reflected in the mirror,
// projected with the simulator's eye poses and field of view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <regex>
#include <sstream>

#include "atomic_file.h"
#include "avatar_source.h"
#include "camera.h"
#include "command_support.h"
#include "png_fixture.h"
#include "pose_solver.h"
#include "profile_io.h"
#include "recording_io.h"
#include "stage_scene.h"
#include "test_support.h"
#include "walkin_offsets.h"
#include "xr_test_support.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

constexpr int kWidth = 256, kHeight = 288;
constexpr int kEvery = 30;  // FITTED_AVATARS_SIM_FRAMES_EVERY

// SA_male's shirt (linear 0.12, 0.24, 0.55), lit: clearly blue. Nothing else in the room is:
// the walls and the sky are grey-blue at most (blue a few levels over red), the floor and the
// wood are warm; only the right foot's tracker is blue, and it is far from the torso.
bool shirt(const unsigned char* p) { return p[2] > p[0] + 45 && p[2] > p[1] + 20; }

class XrRender : public ScratchDirTest {
protected:
    CommandResult session(const std::string& recording, const std::string& tag, const std::string& command = "session --xr") {
        useSimulatorRuntime(dir / "validation.txt", recording);
        const ScopedEnv view("FITTED_AVATARS_SIM_VIEW", std::to_string(width) + "x" + std::to_string(height));
        const ScopedEnv frames("FITTED_AVATARS_SIM_FRAMES", path("frames"));
        const ScopedEnv framesEvery("FITTED_AVATARS_SIM_FRAMES_EVERY", std::to_string(every));
        const ScopedEnv validation("FA_VULKAN_VALIDATION", "1");
        return runFittedAvatars(command + " --out " + path("live"), dir, tag);
    }
    // The session on short.csv (shortRecording) with one of the runtime's settings changed: the
    // recording ends before calibration does (status 1), and neither validation layer has
    // anything to say.
    CommandResult endedSession(const std::string& setting, const std::string& value) {
        const ScopedEnv changed(setting, value);
        const CommandResult s = session(path("short.csv"), "session");
        EXPECT_EQ(s.status, 1) << s.err;
        expectNoValidationMessages(s);
        return s;
    }
    int width = kWidth, height = kHeight;  // the runtime's recommended view size
    int every = kEvery;                    // FITTED_AVATARS_SIM_FRAMES_EVERY
    void expectNoValidationMessages(const CommandResult& r) {
        expectNoXrValidationMessages(dir / "validation.txt", r.out, r.err);
        EXPECT_EQ(r.err.find("Vulkan validation"), std::string::npos) << r.err;
    }
    // What the runtime says at the session's end: how many projection views came with a depth
    // image, of how many submitted (-1, -1 where it did not say).
    static std::pair<long, long> projectionViews(const CommandResult& r) {
        long withDepth = -1, views = -1;
        for (const std::string& line : linesStartingWith(r.err, "fitted-avatars simulator: "))
            std::sscanf(line.c_str(), "fitted-avatars simulator: %ld of %ld projection views came with a depth image",
                        &withDepth, &views);
        return {withDepth, views};
    }
    // The first 1/divisor of simulated user 2's calibration, without its events, as short.csv:
    // a recording the runtime ends before calibration does.
    Recording shortRecording(size_t divisor) {
        EXPECT_EQ(runFittedAvatars("simulate calibration --seed 2 --out " + path("rec.csv"), dir, "simulate").status, 0);
        Recording rec = readRecording(path("rec.csv"));
        rec.frames.resize(rec.frames.size() / divisor);
        rec.events.clear();
        writeRecording(path("short.csv"), rec);
        return rec;
    }
    // The playback frames whose eye images the runtime wrote, in order; each has both eyes.
    std::vector<int> writtenFrames() {
        std::vector<int> frames;
        const std::regex name("frame_([0-9]{6})_left\\.png");
        for (const auto& e : fs::directory_iterator(path("frames"))) {
            std::smatch m;
            const std::string file = e.path().filename().string();
            if (!std::regex_match(file, m, name)) continue;
            frames.push_back(std::stoi(m[1]));
            EXPECT_TRUE(fs::exists(path("frames") + "/" + file.substr(0, 12) + "_right.png")) << file;
        }
        std::sort(frames.begin(), frames.end());
        return frames;
    }
};

// The devices of playback frame k by body part, through a profile's roles of that recording.
PerBodyPart<Pose> devicesAt(const Recording& rec, const Profile& roles, int k) {
    PerBodyPart<Pose> out;
    std::array<bool, kBodyPartCount> seen{};
    for (const DeviceSample& s : rec.frames.at(k).samples)
        for (int part = 0; part < kBodyPartCount; ++part)
            if (rec.devices[s.device].id == roles.roles[part]) out[part] = s.pose, seen[part] = true;
    for (int part = 0; part < kBodyPartCount; ++part) EXPECT_TRUE(seen[part]) << "frame " << k << " part " << part;
    return out;
}

render::Camera eyeCamera(const Pose& head, int eye) {
    return render::frustumCamera(simEyePose(head, eye), kSimTanLeft, kSimTanRight, kSimTanUp, kSimTanDown);
}

// The share of shirt-blue pixels in a (2r+1)^2 window, and their mean x (NaN for none).
std::pair<double, double> shirtAround(const Picture& p, const glm::dvec3& at, int r) {
    int n = 0, all = 0;
    double sumX = 0;
    for (int y = int(at.y) - r; y <= int(at.y) + r; ++y)
        for (int x = int(at.x) - r; x <= int(at.x) + r; ++x) {
            if (x < 0 || y < 0 || x >= p.width || y >= p.height) continue;
            ++all;
            if (shirt(p.at(x, y))) ++n, sumX += x + 0.5;
        }
    return {all ? double(n) / all : 0.0, n ? sumX / n : std::nan("")};
}

// The whole guided calibration drawn in the headset: the same body as `calibrate`, and the eye
// images show the calibrated avatar in the mirror where its geometry says, with parallax.
TEST_F(XrRender, RenderedCalibrationMatchesCalibrateAndShowsTheAvatarInTheMirror) {
    ASSERT_EQ(runFittedAvatars("simulate calibration --seed 4 --out " + path("rec.csv"), dir, "simulate").status, 0);
    const CommandResult s = session(path("rec.csv"), "session");
    ASSERT_EQ(s.status, 0) << s.err;
    expectNoValidationMessages(s);
    EXPECT_NE(s.out.find("frames rendered for both eyes"), std::string::npos) << s.out;
    // The Vulkan validation layer was on the instance the runtime created, so its silence counts.
    EXPECT_NE(s.out.find(", with VK_LAYER_KHRONOS_validation"), std::string::npos) << s.out;
    // XR_KHR_composition_layer_depth: every projection view came with its depth image, which
    // the runtime checked (xr_swapchain_test's EndFrameChecksTheDepthInfo says how).
    EXPECT_NE(s.out.find("each eye's depth goes to the runtime"), std::string::npos) << s.out;
    const auto [withDepth, views] = projectionViews(s);
    EXPECT_GT(views, 0) << s.err;
    EXPECT_EQ(withDepth, views) << s.err;

    const Profile live = readProfile(path("live/profile.json"));
    ASSERT_EQ(runFittedAvatars("calibrate " + path("rec.csv") + " --out " + path("offline.json"), dir, "calibrate").status, 0);
    const Profile offline = readProfile(path("offline.json"));
    const Measurements &a = live.measurements, &b = offline.measurements;
    for (const auto& [name, x, y] : {std::tuple{"eye height", a.eyeHeight, b.eyeHeight},
                                     {"left arm", a.armLengthLeft, b.armLengthLeft},
                                     {"right arm", a.armLengthRight, b.armLengthRight},
                                     {"leg", a.legLength, b.legLength},
                                     {"torso", a.torsoLength, b.torsoLength},
                                     {"neck", a.neckLength, b.neckLength},
                                     {"shoulder width", a.shoulderWidth, b.shoulderWidth}})
        EXPECT_NEAR(x, y, 0.001) << name;
    EXPECT_LT(glm::length(live.joints.neck - offline.joints.neck), 0.001);
    EXPECT_LT(glm::length(live.joints.leftShoulder - offline.joints.leftShoulder), 0.001);
    ASSERT_TRUE(live.joints.leftHip && offline.joints.leftHip);
    EXPECT_LT(glm::length(*live.joints.leftHip - *offline.joints.leftHip), 0.001);
    ASSERT_TRUE(live.walkin);

    // Step 4: the avatar waited 0.8 m to the user's right when the step began, facing the way
    // the HMD faced; the spot is in the session's recording and in its profile.
    const Recording kept = readRecording(path("live/recording.csv"));
    std::vector<RecordingEvent> spots;
    for (const RecordingEvent& e : kept.events)
        if (e.name == "walkin_spot") spots.push_back(e);
    ASSERT_EQ(spots.size(), 1u);
    double spotX = 0, spotZ = 0, spotYaw = 0;
    ASSERT_EQ(std::sscanf(spots[0].args.c_str(), "%lf,%lf,%lf", &spotX, &spotZ, &spotYaw), 3) << spots[0].args;
    EXPECT_DOUBLE_EQ(live.walkin->spot.x, spotX);
    EXPECT_DOUBLE_EQ(live.walkin->spot.z, spotZ);
    EXPECT_DOUBLE_EQ(live.walkin->spot.yawDeg, spotYaw);
    EXPECT_LT(spots[0].time, live.walkin->time);
    const auto poseBefore = [&](const char* id) {
        std::optional<Pose> last;
        for (const Frame& f : kept.frames) {
            if (f.time > spots[0].time) break;
            for (const DeviceSample& d : f.samples)
                if (kept.devices[d.device].id == id) last = d.pose;
        }
        return last;
    };
    const std::optional<Pose> root = poseBefore("user_vive_tracker_htcx_role_waist"), hmd = poseBefore("user_head");
    ASSERT_TRUE(root && hmd);
    EXPECT_NEAR(std::hypot(spotX - root->position.x, spotZ - root->position.z), 0.8, 1e-6);
    // Along the HMD's horizontal right (its facing turned 90 degrees clockwise seen from above).
    Vec3 forward = hmd->rotation * Vec3(0, 0, -1);
    forward.y = 0;
    forward = glm::normalize(forward);
    EXPECT_NEAR((spotX - root->position.x) * -forward.z + (spotZ - root->position.z) * forward.x, 0.8, 1e-6)
        << "to the user's right";
    EXPECT_NEAR(spotYaw, glm::degrees(std::atan2(-forward.x, -forward.z)), 1e-6);

    const Recording rec = readRecording(path("rec.csv"));
    const std::vector<int> frames = writtenFrames();
    // One every kEvery playback frames while the session rendered (from about the first frame
    // to a second after the walk-in press), no more.
    ASSERT_GE(frames.size(), rec.frames.size() / kEvery - 4);
    ASSERT_LE(frames.size(), rec.frames.size() / kEvery + 1);
    for (int k : frames) EXPECT_EQ(k % kEvery, 0);

    // The avatar as the session poses it once calibrated: fitted to the live profile, its
    // measured walk-in offsets, the pose solver on the recording's devices.
    const Avatar avatar = resolveAvatar("SA_male");
    const FittedSkeleton fitted = fitSkeleton(avatar.skeleton, live, ScalingMethod::Fitted);
    const TrackerOffsets offsets =
        computeWalkinOffsets(live, fitted, "SA_male", ScalingMethod::Fitted, WalkinMode::Measured).offsets;
    const PoseSolver solver(fitted, offsets, live, readRecording(path("live/recording.csv")).wristOffset);
    auto jointNamed = [&](const char* name) {
        for (size_t j = 0; j < fitted.skeleton.joints.size(); ++j)
            if (fitted.skeleton.joints[j].name == name) return j;
        ADD_FAILURE() << "no joint " << name;
        return size_t(0);
    };
    const size_t hips = jointNamed("Hips"), neck = jointNamed("Neck");
    // Where the torso's middle is seen in the mirror from each eye at frame k, with the mirror
    // where the session stands it for `facing`.
    auto reflectedTorso = [&](int k, const Pose& facing, int eye) {
        const PerBodyPart<Pose> devices = devicesAt(rec, offline, k);
        std::vector<glm::dmat4> world;
        solver.solve(devices, world);
        const Vec3 torso = 0.5 * (Vec3(world[hips][3]) + Vec3(world[neck][3]));
        const render::Mirror mirror = *render::stageShot(devices, facing, {}, render::View::FirstPerson, 1.0).scene.mirror;
        const Vec3 seen = Vec3(render::reflectionAbout(mirror) * glm::dvec4(torso, 1.0));
        return render::projectToPixel(eyeCamera(devices[index(BodyPart::Head)], eye), seen, kWidth, kHeight);
    };

    // Calibrated: the last frame written after the walk-in press. The session's times start at
    // the recording's first frame.
    const double pressed = rec.frames.front().time + live.walkin->time;
    int after = -1;
    for (int k : frames)
        if (rec.frames[k].time > pressed + 0.05) after = k;
    ASSERT_GE(after, 0) << "no eye image written after the walk-in press";
    const Picture left = loadPicture(path("frames") + "/" + [&] {
        char n[40];
        std::snprintf(n, sizeof n, "frame_%06d_left.png", after);
        return std::string(n);
    }());
    const Picture right = loadPicture(path("frames") + "/" + [&] {
        char n[40];
        std::snprintf(n, sizeof n, "frame_%06d_right.png", after);
        return std::string(n);
    }());
    ASSERT_EQ(left.width, kWidth);
    ASSERT_EQ(left.height, kHeight);
    ASSERT_EQ(right.width, kWidth);
    const Pose walkinFacing = live.walkin->devices[index(BodyPart::Head)];
    const glm::dvec3 atLeft = reflectedTorso(after, walkinFacing, 0), atRight = reflectedTorso(after, walkinFacing, 1);
    ASSERT_TRUE(atLeft.z > 0 && atLeft.z < 1 && atLeft.x > 10 && atLeft.x < kWidth - 10 && atLeft.y > 10 &&
                atLeft.y < kHeight - 10)
        << "the reflected torso is not in the left eye's view: " << atLeft.x << ", " << atLeft.y;
    const auto [coveredLeft, meanLeft] = shirtAround(left, atLeft, 3);
    const auto [coveredRight, meanRight] = shirtAround(right, atRight, 3);
    EXPECT_GE(coveredLeft, 0.8) << "left eye, at " << atLeft.x << ", " << atLeft.y;
    EXPECT_GE(coveredRight, 0.8) << "right eye, at " << atRight.x << ", " << atRight.y;
    // Parallax: the shirt seen in the mirror (about 3 m away) sits further right in the left
    // eye's picture, by as much as the geometry says (a few pixels: 64 mm over 3 m at 147 px
    // a unit of tangent), measured on the shirt pixels around it.
    const double predicted = atLeft.x - atRight.x;
    EXPECT_GT(predicted, 1.5);
    const auto [wideLeft, centreLeft] = shirtAround(left, atLeft, 12);
    const auto [wideRight, centreRight] = shirtAround(right, atLeft, 12);  // the same window
    EXPECT_NEAR(centreLeft - centreRight, predicted, 1.0);
    EXPECT_NE(left.rgb, right.rgb);

    // Before the avatar appears (a frame in the arm circles, a fifth of the way in), the same
    // check finds no shirt there: what the mirror shows is the room and the devices.
    int early = frames.front();
    for (int k : frames)
        if (k <= static_cast<int>(rec.frames.size()) / 5) early = k;
    Pose firstHead;
    for (const DeviceSample& d : rec.frames.front().samples)
        if (rec.devices[d.device].id == offline.roles[index(BodyPart::Head)]) firstHead = d.pose;
    const glm::dvec3 earlyAt = reflectedTorso(early, firstHead, 0);
    char n[40];
    std::snprintf(n, sizeof n, "frame_%06d_left.png", early);
    const Picture before = loadPicture(path("frames") + "/" + n);
    ASSERT_TRUE(earlyAt.z > 0 && earlyAt.z < 1 && earlyAt.x > 3 && earlyAt.x < kWidth - 3 && earlyAt.y > 3 &&
                earlyAt.y < kHeight - 3);
    EXPECT_LT(shirtAround(before, earlyAt, 3).first, 0.2) << "frame " << early;
}

// A recording that ends mid-calibration: the runtime ends the rendered session, which ends
// cleanly (swapchains, session, Vulkan device in that order, nothing for either validation
// layer to say), keeps what it recorded and says which step it stopped in.
TEST_F(XrRender, TheRuntimeEndingTheSessionEndsItCleanly) {
    const Recording rec = shortRecording(6);  // into the arm circles
    const CommandResult s = session(path("short.csv"), "session");
    EXPECT_EQ(s.status, 1) << s.err;
    const std::vector<std::string> ours = linesStartingWith(s.err, "fitted-avatars session:");
    ASSERT_EQ(ours.size(), 1u) << s.err;
    EXPECT_NE(ours[0].find("ended before calibration did"), std::string::npos) << s.err;
    expectNoValidationMessages(s);
    EXPECT_EQ(readRecording(path("live/recording.csv")).frames.size(), rec.frames.size());
    EXPECT_FALSE(fs::exists(path("live/profile.json")));
    // Every kEvery-th frame, but those where the HMD was not tracked: the views are not
    // located then, and the session submits no layer (the simulated user's tracking drops out).
    size_t expected = 0;
    for (size_t k = 0; k < rec.frames.size(); k += kEvery)
        for (const DeviceSample& d : rec.frames[k].samples)
            if (rec.devices[d.device].kind == DeviceKind::Hmd) ++expected;
    EXPECT_LT(expected, (rec.frames.size() + kEvery - 1) / kEvery);  // this recording has such a frame
    EXPECT_EQ(writtenFrames().size(), expected);
}

// The main job with no choice made (cli.md): a live runtime with a headset takes the session,
// drawn for the eyes, and says so; here one short enough to end in the T-pose.
TEST_F(XrRender, TheMainJobRunsInTheHeadsetOfALiveRuntime) {
    shortRecording(40);
    // A moment of views that are not numbers (the headset's poses so): those frames are not drawn.
    const ScopedEnv garbage("FITTED_AVATARS_SIM_GARBAGE", "head:0.2:0.2");
    const CommandResult s = session(path("short.csv"), "main", "");
    EXPECT_NE(s.out.find("frames not drawn: the runtime located the eyes at views that are not usable"), std::string::npos)
        << s.out;
    EXPECT_EQ(s.status, 1) << s.err;
    EXPECT_NE(s.out.find("has a headset: the session runs in it"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("frames rendered for both eyes"), std::string::npos) << s.out;
    const std::vector<std::string> ours = linesStartingWith(s.err, "fitted-avatars session:");
    ASSERT_EQ(ours.size(), 1u) << s.err;
    EXPECT_NE(ours[0].find("ended before calibration did, during 1"), std::string::npos) << s.err;
    expectNoValidationMessages(s);
    EXPECT_FALSE(writtenFrames().empty());
}

// A runtime without XR_KHR_composition_layer_depth (FITTED_AVATARS_SIM_DEPTH=none): the session
// says so and submits its layers without depth, which the runtime would refuse otherwise.
TEST_F(XrRender, WithoutTheDepthExtensionNoDepthIsSubmitted) {
    shortRecording(20);
    const CommandResult s = endedSession("FITTED_AVATARS_SIM_DEPTH", "none");
    EXPECT_NE(s.out.find("the runtime offers no XR_KHR_composition_layer_depth"), std::string::npos) << s.out;
    const auto [withDepth, views] = projectionViews(s);
    EXPECT_GT(views, 0) << s.err;
    EXPECT_EQ(withDepth, 0) << s.err;
}

// A runtime that throttles the application: xrWaitFrame's shouldRender is false on two frames
// in three (FITTED_AVATARS_SIM_RENDER_EVERY). The session draws only the frames it is asked to
// and ends the others with no layer, and records every frame all the same.
TEST_F(XrRender, OnlyTheFramesTheRuntimeAsksForAreDrawn) {
    const Recording rec = shortRecording(20);
    every = 1;
    const CommandResult s = endedSession("FITTED_AVATARS_SIM_RENDER_EVERY", "3");
    EXPECT_EQ(readRecording(path("live/recording.csv")).frames.size(), rec.frames.size());
    // Every third frame where the HMD was tracked (else the views are not located and no layer
    // is submitted, as above).
    std::vector<int> expected;
    for (size_t k = 0; k < rec.frames.size(); k += 3)
        for (const DeviceSample& d : rec.frames[k].samples)
            if (rec.devices[d.device].kind == DeviceKind::Hmd) expected.push_back(static_cast<int>(k));
    ASSERT_GT(expected.size(), 20u);
    EXPECT_EQ(writtenFrames(), expected);
    const auto [withDepth, views] = projectionViews(s);
    EXPECT_EQ(views, 2 * static_cast<long>(expected.size())) << s.err;
}

// A runtime unlike the simulator's defaults (issue 20): an odd recommended view size, wider
// than tall, and its swapchain formats in the reverse order of preference. The session picks
// its own formats from the list and draws at the size asked for.
TEST_F(XrRender, AnOddViewSizeAndFormatsInAnotherOrderAreDrawn) {
    shortRecording(20);
    width = 317;
    height = 201;
    const CommandResult s = endedSession("FITTED_AVATARS_SIM_FORMATS", "reversed");
    const std::vector<int> frames = writtenFrames();
    ASSERT_FALSE(frames.empty());
    char name[64];
    std::snprintf(name, sizeof name, "/frame_%06d_left.png", frames.front());
    const Picture eye = loadPicture(path("frames") + name);
    EXPECT_EQ(eye.width, 317);
    EXPECT_EQ(eye.height, 201);
}

}  // namespace
}  // namespace fa
