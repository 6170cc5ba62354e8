// The headless session's pictures of each step (issue 7): one per step, each showing what that
// step should: no avatar while calibrating, the fitted avatar from step 3 on, the avatar on
// the user at the walk-in, seen from the eyes in the mirror and from above. Rendered with the
// Vulkan validation layer on; any warning or error fails.
#include <gtest/gtest.h>

#include <cstdlib>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "atomic_file.h"
#include "avatar_coupling.h"
#include "avatar_source.h"
#include "command_support.h"
#include "session_pictures.h"
#include "simulation.h"

namespace fa {
namespace {

struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

Picture load(const std::filesystem::path& file) {
    const std::string png = readWholeFile(file);
    Picture p;
    int channels = 0;
    unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()),
                                                &p.width, &p.height, &channels, 3);
    if (!data) ADD_FAILURE() << file << " is not a PNG";
    if (data) p.rgb.assign(data, data + size_t(p.width) * p.height * 3);
    stbi_image_free(data);
    return p;
}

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

class SessionPictures : public testing_support::ScratchDirTest {};

TEST_F(SessionPictures, OnePerStepShowingWhatTheStepShows) {
    setenv("FA_VULKAN_VALIDATION", "1", 1);
    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 2);
    StepTimes times;
    Profile profile = calibrateRecording(sim.recording, {}, {}, [&](CalibrationStep s, double t) { times.note(s, t); });
    const Avatar avatar = resolveAvatar("SA_female");
    coupleAvatar(profile, avatar.skeleton, "SA_female", ScalingMethod::Fitted, WalkinMode::Measured);
    // The step ends, in order, at the flow's own moments.
    EXPECT_NEAR(times.tpose, profile.tpose->time, 1e-9);
    EXPECT_NEAR(times.walkin, profile.walkin->time, 1e-9);
    EXPECT_LT(times.tpose, times.armCircles);
    EXPECT_LT(times.armCircles, times.headRotations);
    EXPECT_LT(times.headRotations, times.legSwings);
    EXPECT_LT(times.legSwings, times.walkin);

    const std::vector<StepPicture> written = writeStepPictures(sim.recording, profile, avatar, "SA_female", times, dir);
    ASSERT_EQ(written.size(), 7u);
    std::map<std::string, Picture> p;
    for (const StepPicture& w : written) {
        p[w.file] = load(dir / w.file);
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
    unsetenv("FA_VULKAN_VALIDATION");
}

}  // namespace
}  // namespace fa
