// The guided calibration, live: the OpenXR program's frame loop feeds the devices at each
// predicted display time to the recording and to the calibration flow, until the flow is done
// (then the session asks the runtime to end) or the runtime ends the session.
#include "xr_session.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "avatar_coupling.h"
#include "avatar_source.h"
#include "calibration_flow.h"
#include "controller_models.h"
#include "error.h"
#include "profile_io.h"
#include "recording_io.h"
#include "xr_check.h"
#include "xr_device_source.h"
#include "xr_input.h"
#include "xr_program.h"

namespace fa {
namespace {

void print(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

int fail(const std::string& line) {
    std::fprintf(stderr, "fitted-avatars session: %s\n", line.c_str());
    return 1;
}

}  // namespace

int runXrHeadlessSession(const XrSessionOptions& options) {
    const Skeleton avatar = resolveAvatarSkeleton(options.avatarName);
    const std::filesystem::path recordingPath = options.out / "recording.csv";
    std::optional<CalibrationFlow> flow;
    try {
        // What the runtime or an API layer complains of goes to stderr as it comes.
        xr::Program program({.applicationName = "fitted-avatars", .graphics = nullptr, .debugMessenger = true,
                             .log = print,
                             .debugLog = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }});
        program.createSession();
        xr::Input input(program, print);
        if (!input.hasTrackers())
            return fail("the OpenXR runtime '" + program.runtimeName() +
                        "' offers no XR_HTCX_vive_tracker_interaction, and calibration needs the three body "
                        "trackers (README, \"OpenXR and the simulator runtime\")");
        program.onEvent = [&input](const XrEventDataBuffer& event) { input.onEvent(event); };
        xr::DeviceSource source(input);
        // Only once a runtime is there: without one, nothing is left behind.
        std::error_code ec;
        std::filesystem::create_directories(options.out, ec);
        if (ec) throw InputError("cannot create '" + options.out.string() + "': " + ec.message());

        const Vec3 wristOffset = xr::wristOffsetOf(input.handProfile());
        char offset[96];
        std::snprintf(offset, sizeof offset, "%.17g,%.17g,%.17g", wristOffset.x, wristOffset.y, wristOffset.z);
        // Headless there is no avatar to show, so the walk-in spot is the format's default: the
        // stage origin, facing -Z.
        RecordingWriter writer(recordingPath,
                               {{"source", "fitted-avatars session --xr --headless (" + program.runtimeName() + ")"},
                                {"wrist_offset", offset}},
                               wristOffset);
        flow.emplace(source.devices(), wristOffset, CalibrationOptions{}, print);
        print("stand in a T-pose and press a trigger");
        bool exitAsked = false;
        while (program.pollEvents()) {
            if (!program.sessionRunning()) {
                // IDLE or waiting for READY: nothing to show, so do not spin.
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                continue;
            }
            const XrFrameState frame = program.beginFrame();
            if (program.focused() && !flow->done()) {
                if (std::optional<Frame> f = source.frameAt(frame.predictedDisplayTime)) {
                    writer.writeFrame(*f, source.devices());
                    flow->addFrame(*f);
                }
            }
            program.endFrame(frame);
            if (flow->done() && !exitAsked) {
                program.requestExit();
                exitAsked = true;
            }
        }
        writer.close();
    } catch (const xr::XrFailure& e) {
        if (e.result() == XR_ERROR_RUNTIME_UNAVAILABLE || e.result() == XR_ERROR_RUNTIME_FAILURE)
            return fail(std::string(e.what()) +
                        " (no OpenXR runtime could be loaded: start one, or set XR_RUNTIME_JSON to a runtime's "
                        "manifest, such as the simulator's fitted-avatars-simulator.json beside this program)");
        return fail(e.what());
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        return fail(e.what());
    }
    std::printf("recording written to %s\n", recordingPath.c_str());
    if (!flow || !flow->done())
        return fail("the OpenXR session ended before calibration did, during " +
                    (flow ? flow->status() : std::string("the start")));
    Profile profile = flow->profile();
    coupleAvatar(profile, avatar, options.avatarName, ScalingMethod::Fitted, WalkinMode::Measured, print);
    writeProfile(options.out / "profile.json", profile);
    std::printf("profile written to %s\n", (options.out / "profile.json").c_str());
    return 0;
}

}  // namespace fa
