// A recording from the second family of simulated people (engine/cohort/), as a file: a fixed
// script that does not wait for prompts, as recordings made elsewhere do, and its truth. The
// tests' glitch fixture (tests/fixtures/cohort_glitch.csv) was written by it.
//
// usage: cohort-simulate --style NAME --seed S --out FILE.csv [--truth FILE.txt]
// Times are written to 10 us, positions to 0.1 mm and quaternions to 1e-6, which keeps a
// minute's recording near a megabyte at 72 Hz; all far below the jitter.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "cohort.h"
#include "error.h"
#include "recording_io.h"

namespace {

// The double nearest to v written with `decimals` decimals, so that the file's shortest
// round-trip form is that short too.
double rounded(double v, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return std::strtod(text, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
    std::string styleName, out, truthOut;
    std::uint64_t seed = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string a = argv[i];
        if (a == "--style") styleName = argv[i + 1];
        else if (a == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (a == "--out") out = argv[i + 1];
        else if (a == "--truth") truthOut = argv[i + 1];
    }
    const std::optional<fa::cohort::Style> style = fa::cohort::findStyle(styleName);
    if (!style || out.empty()) {
        std::fprintf(stderr, "usage: cohort-simulate --style NAME --seed S --out FILE.csv [--truth FILE.txt]\n");
        return 2;
    }
    fa::cohort::Take take = fa::cohort::record(fa::cohort::drawPerson(seed), *style, seed);
    for (fa::Frame& f : take.recording.frames) {
        f.time = rounded(f.time, 5);
        for (fa::DeviceSample& s : f.samples) {
            s.pose.position = fa::Vec3(rounded(s.pose.position.x, 4), rounded(s.pose.position.y, 4),
                                       rounded(s.pose.position.z, 4));
            // Rounded after normalising: 1e-6 per component leaves the norm within 1e-5 of 1,
            // far inside recording-v1.md's 1e-3.
            const fa::Quat q = glm::normalize(s.pose.rotation);
            s.pose.rotation = fa::Quat(rounded(q.w, 6), rounded(q.x, 6), rounded(q.y, 6), rounded(q.z, 6));
        }
    }
    try {
        fa::writeRecording(out, take.recording);
    } catch (const fa::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    if (!truthOut.empty()) {
        std::ofstream t(truthOut);
        t << take.truth.describe() << "\n" << style->describe() << "\n";
    }
    std::printf("%s: %zu frames, %.1f s\n", out.c_str(), take.recording.frames.size(),
                take.recording.frames.empty() ? 0.0 : take.recording.frames.back().time);
    return 0;
}
