// render-benchmark [--frames N] [--width W --height H] [--samples 4|1] [--validation]
// Frame time of the mirror scene, headless: a simulated user (seed 1) calibrated, SA_male
// fitted and posed at the walk-in, seen from the eyes toward the mirror; every frame renders
// the whole scene (mirror pass included) and reads the picture back to the CPU. Prints the
// device, the median and mean milliseconds a frame, and the same without the mirror. For scale,
// ENVIRONMENT.md's vkcube took about 17 ms a frame at 1280x720 under Xvfb on a 2-core machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "avatar_source.h"
#include "calibration_flow.h"
#include "recorded_moment.h"
#include "renderer.h"
#include "simulation.h"
#include "stage_scene.h"

using namespace fa;

namespace {

struct Timing {
    double median = 0, mean = 0;
};

Timing timeFrames(render::Renderer& renderer, const render::Shot& shot, int frames) {
    std::vector<double> ms;
    renderer.render(shot.scene, shot.camera);  // warm: pipelines compiled, memory touched
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(shot.scene, shot.camera);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    Timing t;
    for (double m : ms) t.mean += m / frames;
    std::sort(ms.begin(), ms.end());
    t.median = ms[ms.size() / 2];
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 100;
    unsigned width = 1280, height = 720;
    bool validation = false, multisampling = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
        else if (a == "--width" && i + 1 < argc) width = unsigned(std::atoi(argv[++i]));
        else if (a == "--height" && i + 1 < argc) height = unsigned(std::atoi(argv[++i]));
        else if (a == "--validation") validation = true;
        else if (a == "--samples" && i + 1 < argc) multisampling = std::string(argv[++i]) != "1";
        else {
            std::fprintf(stderr, "usage: render-benchmark [--frames N] [--width W --height H] [--samples 4|1] [--validation]\n");
            return 2;
        }
    }
    if (frames < 1) frames = 1;

    const Simulation sim = simulate(SimScript::Calibration, SimulatedBody{}, 1);
    const Profile profile = calibrateRecording(sim.recording, {});
    const Avatar avatar = resolveAvatar("SA_male");
    const double time = sim.recording.frames.back().time;
    RecordedMoment moment =
        recordedMoment(sim.recording, "simulation", profile, "profile", avatar, "SA_male", time);
    const render::Shot shot =
        render::stageShot(moment.devices, moment.facing, moment.palette, render::View::Mirror, double(width) / height);

    auto context = render::GpuContextBuilder().requestValidation(validation).multisampling(multisampling).build();
    if (!context) {
        std::fprintf(stderr, "render-benchmark: %s\n", context.error().c_str());
        return 1;
    }
    auto renderer = render::Renderer::build(*context.value(), width, height);
    if (!renderer) {
        std::fprintf(stderr, "render-benchmark: %s\n", renderer.error().c_str());
        return 1;
    }
    renderer.value()->setAvatar(avatar);
    const Timing withMirror = timeFrames(*renderer.value(), shot, frames);
    render::Shot plain = shot;
    plain.scene.mirror.reset();
    const Timing without = timeFrames(*renderer.value(), plain, frames);
    std::printf("render-benchmark: %s, %ux%u, %d samples, %d frames, readback included\n",
                context.value()->deviceName().c_str(), width, height, int(context.value()->pictureSamples()), frames);
    std::printf("  mirror scene:    median %.2f ms, mean %.2f ms a frame\n", withMirror.median, withMirror.mean);
    std::printf("  without mirror:  median %.2f ms, mean %.2f ms a frame\n", without.median, without.mean);
    std::printf("  (vkcube, ENVIRONMENT.md: about 17 ms a frame at 1280x720 under Xvfb, 2 cores)\n");
    const int problems = context.value()->validation().warningsAndErrors();
    renderer.value().reset();
    if (problems) {
        std::fprintf(stderr, "render-benchmark: %d validation warnings or errors\n", problems);
        return 1;
    }
    return 0;
}
