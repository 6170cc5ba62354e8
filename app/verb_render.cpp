// `fitted-avatars render REC.csv --time T --profile P.json [--avatar NAME|FILE]
//  --view mirror|top|first-person --out SHOT.png`
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "app_environment.h"
#include "arguments.h"
#include "atomic_file.h"
#include "avatar_source.h"
#include "error.h"
#include "gpu_context.h"
#include "png_file.h"
#include "profile_io.h"
#include "recorded_moment.h"
#include "recording_io.h"
#include "renderer.h"
#include "stage_scene.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kRenderHelp = R"(usage: fitted-avatars render REC.csv --time T --profile P.json [--avatar NAME|FILE] --view mirror|top|first-person --out SHOT.png
                              [--spring-bones on|off]

A picture (PNG, 1280x720) of the recorded moment T (seconds into the recording): the avatar,
fitted and posed from the devices with the profile's calibration as `animate` does, in a room
with a floor grid and a mirror standing 1.5 m in front of where the user faced at the walk-in
(the profile's walk-in HMD pose; else its T-pose; else the HMD at T). Each device is drawn at
its pose, coloured by role: head yellow, left hand red, right hand green, root purple, left
foot orange, right foot blue. Each device holds its last pose before T.
--view     mirror: from the user's eyes (the HMD) toward the mirror, which reflects the room,
           the avatar and the devices as a real mirror does (the left hand on the left);
           first-person: from the HMD, looking where it looks;
           top: orthographic from above, 2.8 m tall, centred on the root tracker, the user's
           walk-in facing up the picture, the devices drawn over everything
--avatar   a preset or a .glb, .gltf or .vrm file; default the avatar of the profile's
           offsets, else SA_male (fitted method)
--spring-bones on|off  the avatar's spring bones (a VRM's hair, skirts), stepped at 90 Hz from
           the moment all six devices were first seen up to T, so the same T gives the same
           picture (default on); off: the pose solver's pose alone
Headless: needs no display; runs on the best Vulkan device (a discrete GPU, else lavapipe).
With FA_VULKAN_VALIDATION=1 in the environment the Khronos validation layer is enabled and any
warning or error it reports makes the verb fail (exit status 1).
)";

namespace {

constexpr uint32_t kWidth = 1280, kHeight = 720;

render::View parseView(const std::string& v) {
    if (v == "mirror") return render::View::Mirror;
    if (v == "top") return render::View::Top;
    if (v == "first-person") return render::View::FirstPerson;
    throw UsageError("--view '" + v + "' is not mirror, top or first-person");
}

double parseTime(const std::string& text) {
    double t = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, t);
    if (ec != std::errc() || ptr != end || !std::isfinite(t))
        throw UsageError("--time '" + text + "' is not a number of seconds");
    return t;
}

}  // namespace

int runRender(const VerbArgs& argv) {
    const Arguments args(argv, {"--time", "--profile", "--avatar", "--view", "--out", "--spring-bones"});
    if (args.help()) {
        std::fputs(kRenderHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one REC.csv");
    const double time = parseTime(args.required("--time"));
    const render::View view = parseView(args.required("--view"));
    const std::string out = args.required("--out");
    const std::string profilePath = args.required("--profile");
    const std::string recordingPath = args.positionals()[0];
    const bool springBones = args.onOff("--spring-bones", true);
    const Recording recording = readRecording(recordingPath);
    const Profile profile = readProfile(profilePath);
    const std::string avatarName =
        args.value("--avatar").value_or(profile.offsets ? profile.offsets->avatar : std::string(kDefaultAvatar));

    if (recording.frames.empty() || time < recording.frames.front().time || time > recording.frames.back().time) {
        char range[96] = "it has no samples";
        if (!recording.frames.empty())
            std::snprintf(range, sizeof range, "it runs from %g to %g s", recording.frames.front().time,
                          recording.frames.back().time);
        throw UsageError("--time " + args.required("--time") + " is outside " + recordingPath + " (" + range + ")");
    }

    const Avatar avatar = resolveAvatar(avatarName);
    RecordedMoment moment =
        recordedMoment(recording, recordingPath, profile, profilePath, avatar, avatarName, time, springBones);
    const render::Shot shot =
        render::stageShot(moment.devices, moment.facing, std::move(moment.palette), view, double(kWidth) / kHeight);

    // A GPU failure is status 1 (cli.md): not the input's fault.
    auto context = render::GpuContextBuilder().requestValidation(vulkanValidationRequested()).build();
    if (!context) {
        std::fprintf(stderr, "fitted-avatars render: %s\n", context.error().c_str());
        return 1;
    }
    auto renderer = render::Renderer::build(*context.value(), kWidth, kHeight);
    if (!renderer) {
        std::fprintf(stderr, "fitted-avatars render: %s\n", renderer.error().c_str());
        return 1;
    }
    try {
        renderer.value()->setAvatar(avatar);
    } catch (const std::invalid_argument& e) {
        // An avatar the renderer cannot draw (too many joints, a texture too large) is bad
        // input: exit status 2 with the renderer's reason, which names the avatar.
        throw InputError(e.what());
    }
    const render::RgbaImage picture = renderer.value()->render(shot.scene, shot.camera);
    const std::string png = render::encodePng(picture);
    const std::string device = context.value()->deviceName();
    const render::ValidationLog& log = context.value()->validation();
    renderer.value().reset();
    const int problems = log.warningsAndErrors();
    if (problems > 0) {
        for (const std::string& m : log.messages()) std::fprintf(stderr, "%s\n", m.c_str());
        std::fprintf(stderr, "fitted-avatars render: %d Vulkan validation warnings or errors\n", problems);
        return 1;
    }
    writeFileAtomically(out, png);
    std::printf("render: %s view of %s at %g s (%ux%u, %s), written to %s\n", render::viewName(view),
                avatarName.c_str(), time, kWidth, kHeight, device.c_str(), out.c_str());
    return 0;
}

}  // namespace fa
