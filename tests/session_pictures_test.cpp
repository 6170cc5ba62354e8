// The headless session's pictures of each step (issue 7): one per step, each showing what that
// step should: no avatar while calibrating, the fitted avatar from step 3 on, the avatar on
// the user at the walk-in, seen from the eyes in the mirror and from above. Rendered with the
// Vulkan validation layer on; any warning or error fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include "atomic_file.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "command_support.h"
#include "png_fixture.h"
#include "session_pictures.h"
#include "simulation.h"
#include "scene.h"
#include "test_support.h"

namespace fa {
namespace {

using testing_support::Picture;
using testing_support::loadPicture;

// The share of pixels whose colour differs by more than a little (lighting is deterministic,
// so equal scenes give equal pixels; 12 levels of 255 absorb rasterisation at the edges).
double differing(const Picture& a, const Picture& b) {
    if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 1.0;
    size_t n = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
        if (d > 12) ++n;
    }
    return double(n) / double(a.rgb.size() / 3);
}

// Pixels of this role's colour, strongly saturated: the role's device and step 2's dots (the
// spheres' shells, a third of the colour over grey, are too pale to count).
size_t strongly(const Picture& p, BodyPart role) {
    auto chroma = [](glm::vec3 c) { return c / std::max(c.r + c.g + c.b, 1e-6f); };
    size_t n = 0;
    for (size_t i = 0; i + 2 < p.rgb.size(); i += 3) {
        const glm::vec3 c(std::pow(p.rgb[i] / 255.0f, 2.2f), std::pow(p.rgb[i + 1] / 255.0f, 2.2f),
                          std::pow(p.rgb[i + 2] / 255.0f, 2.2f));
        const float top = std::max({c.r, c.g, c.b}), low = std::min({c.r, c.g, c.b});
        if (top < 0.02f || (top - low) / top < 0.6f) continue;
        int best = -1;
        float bestDistance = 1e9f;
        for (int part = 0; part < kBodyPartCount; ++part) {
            const float d = glm::length(chroma(c) - chroma(render::roleColour(BodyPart(part))));
            if (d < bestDistance) bestDistance = d, best = part;
        }
        n += best == index(role);
    }
    return n;
}

class SessionPictures : public testing_support::ScratchDirTest {};

TEST_F(SessionPictures, OnePerStepShowingWhatTheStepShows) {
    const testing_support::ScopedEnv validation("FA_VULKAN_VALIDATION", "1");
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 2);
    StepTimes times;
    Profile profile = calibrateRecording(sim.recording, {}, {},
                                         [&](CalibrationStep s, double t, const CalibrationFlow& f) { times.note(s, t, f); });
    const Avatar avatar = resolveAvatar("SA_female");
    coupleAvatar(profile, avatar.skeleton, "SA_female", ScalingMethod::Fitted, WalkinMode::Measured);
    // The step ends, in order, at the flow's own moments.
    EXPECT_NEAR(times.tpose, profile.tpose->time, 1e-9);
    EXPECT_NEAR(times.walkin, profile.walkin->time, 1e-9);
    EXPECT_LT(times.tpose, times.armCircles);
    EXPECT_LT(times.armCircles, times.headRotations);
    EXPECT_LT(times.headRotations, times.legSwings);
    EXPECT_LT(times.legSwings, times.walkin);

    // Step 2's captures as the flow fitted them: the spheres' centres are the profile's joints,
    // the shoulders' as far off as the profile says they were moved about the neck.
    ASSERT_TRUE(times.leftShoulder.fit && times.rightShoulder.fit && times.neck.fit);
    EXPECT_GE(times.leftShoulder.points.size(), 20u);
    EXPECT_GE(times.neck.points.size(), 20u);
    const auto& leftFit = profile.fit[static_cast<int>(FitName::LeftShoulder)];
    const auto& rightFit = profile.fit[static_cast<int>(FitName::RightShoulder)];
    ASSERT_TRUE(leftFit && leftFit->movedBySymmetry && rightFit && rightFit->movedBySymmetry);
    EXPECT_NEAR(glm::length(times.leftShoulder.fit->centre - profile.joints.leftShoulder), *leftFit->movedBySymmetry, 1e-9);
    EXPECT_NEAR(glm::length(times.rightShoulder.fit->centre - profile.joints.rightShoulder), *rightFit->movedBySymmetry, 1e-9);
    EXPECT_LT(*leftFit->movedBySymmetry, 0.01);
    EXPECT_LT(*rightFit->movedBySymmetry, 0.01);
    EXPECT_LT(glm::length(times.neck.fit->centre - profile.joints.neck), 1e-9);

    const std::vector<StepPicture> written = writeStepPictures(sim.recording, profile, avatar, "SA_female", times, dir, {}, true);
    ASSERT_EQ(written.size(), 7u);
    std::map<std::string, Picture> p;
    for (const StepPicture& w : written) {
        p[w.file] = loadPicture(dir / w.file);
        EXPECT_GT(p[w.file].width, 0) << w.file;
    }
    // Step 3 is step 2c's moment and view with the fitted avatar added: they differ where it
    // stands, a good part of the picture, and nowhere else much.
    const double avatarShare = differing(p["step2c_leg_swings.png"], p["step3_fitted_avatar.png"]);
    EXPECT_GT(avatarShare, 0.01);
    EXPECT_LT(avatarShare, 0.5);
    // While calibrating the user moves: the arm circles' picture is not the T-pose's.
    EXPECT_GT(differing(p["step1_tpose.png"], p["step2a_arm_circles.png"]), 0.0005);
    // The walk-in from the eyes and from above are different pictures of one moment.
    EXPECT_GT(differing(p["step4_walkin_mirror.png"], p["step4_walkin_top.png"]), 0.2);
    // Steps 2a and 2b show their point clouds and spheres (Fig. 5), in the colours of the
    // devices that made them: the arm circles' red (left controller) and green (right), the head
    // rotations' yellow (the HMD). Pictures of one moment without them have few such pixels.
    const StepTimes none{times.tpose, times.armCircles, times.headRotations, times.legSwings, times.walkin, {}, {}, {}};
    const std::filesystem::path bare = dir / "without";
    std::filesystem::create_directories(bare);
    writeStepPictures(sim.recording, profile, avatar, "SA_female", none, bare, {}, true);
    EXPECT_GT(strongly(p["step2a_arm_circles.png"], BodyPart::LeftHand),
              strongly(loadPicture(bare / "step2a_arm_circles.png"), BodyPart::LeftHand) + 100);
    EXPECT_GT(strongly(p["step2a_arm_circles.png"], BodyPart::RightHand),
              strongly(loadPicture(bare / "step2a_arm_circles.png"), BodyPart::RightHand) + 100);
    EXPECT_GT(strongly(p["step2b_head_rotations.png"], BodyPart::Head),
              strongly(loadPicture(bare / "step2b_head_rotations.png"), BodyPart::Head) + 50);
    // And only those two: the others are the same with or without the captures.
    for (const char* same : {"step1_tpose.png", "step2c_leg_swings.png", "step4_walkin_top.png"})
        EXPECT_EQ(differing(p[same], loadPicture(bare / same)), 0.0) << same;
}

TEST(SessionStep2Drawing, EachStepDrawsOnlyItsOwnCaptures) {
    StepTimes t;
    t.leftShoulder = {{Vec3(0.8, 1.4, 0), Vec3(0.7, 1.5, 0)}, SphereFit{Vec3(0.2, 1.4, 0), 0.6}};
    t.rightShoulder = {{Vec3(-0.8, 1.4, 0)}, std::nullopt};  // not converged: points, no sphere
    t.neck = {{Vec3(0, 1.6, -0.1)}, SphereFit{Vec3(0, 1.5, 0), 0.12}};
    const Step2Drawing arms = step2Drawing(t, CalibrationStep::ArmCircles);
    ASSERT_EQ(arms.points.size(), 2u);
    EXPECT_EQ(arms.points[0].points.size(), 2u);
    EXPECT_EQ(arms.points[0].colour, render::roleColour(BodyPart::LeftHand));
    EXPECT_EQ(arms.points[1].colour, render::roleColour(BodyPart::RightHand));
    ASSERT_EQ(arms.spheres.size(), 1u);
    EXPECT_EQ(arms.spheres[0].radius, 0.6);
    EXPECT_FALSE(arms.spheres[0].withHeadset);
    const Step2Drawing head = step2Drawing(t, CalibrationStep::HeadRotations);
    ASSERT_EQ(head.points.size(), 1u);
    ASSERT_EQ(head.spheres.size(), 1u);
    // The HMD's own cloud surrounds the eyes: seen only in the mirror (scene.h).
    EXPECT_TRUE(head.points[0].withHeadset);
    EXPECT_TRUE(head.spheres[0].withHeadset);
    for (CalibrationStep other : {CalibrationStep::TPose, CalibrationStep::LegSwings, CalibrationStep::WalkIn}) {
        EXPECT_TRUE(step2Drawing(t, other).points.empty());
        EXPECT_TRUE(step2Drawing(t, other).spheres.empty());
    }
}

}  // namespace
}  // namespace fa
