// `fitted-avatars simulate SCRIPT [--body BODY.json] [--seed N] --out REC.csv [--truth TRUTH.csv]`
#include <cctype>
#include <cstdio>

#include "arguments.h"
#include "atomic_file.h"
#include "recording_io.h"
#include "simulation.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kSimulateHelp = R"(usage: fitted-avatars simulate SCRIPT [--body BODY.json] [--seed N] --out REC.csv [--truth TRUTH.csv]

A simulated user performs SCRIPT and is recorded as the six devices would report it
(recording-v1.md), with tracking's imperfections: sub-millimetre jitter, dropped samples,
uneven sample times, device ids in no particular order, any place and facing in the stage.

SCRIPT       calibration  T-pose and trigger, arm circles, head rotations, leg swings,
                          a walk to the walk-in spot, T-pose and trigger (72.5 s)
             arms         the paper's ArmsMovExercise: arm circles, arms up and forward (22 s)
             legs         hands on the top of the legs, squats (17 s)
             free         free movement in front of the mirror (30 s)
--body F     the body's dimensions (engine/README.md, "Body file"); default: the standard body
--seed N     the person's place, devices and style (default 1); the same seed gives the
             same devices in the same place in every script
--out F      the recording
--truth F    the true joints at every sample, in the form of animate's JOINTS.csv
)";

int runSimulate(const VerbArgs& argv) {
    const Arguments args(argv, {"--body", "--seed", "--out", "--truth"});
    if (args.help()) {
        std::fputs(kSimulateHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one SCRIPT");
    const auto script = parseSimScript(args.positionals()[0]);
    if (!script) throw UsageError("SCRIPT '" + args.positionals()[0] + "' is not calibration, arms, legs or free");
    const std::string out = args.required("--out");
    std::uint64_t seed = 1;
    if (auto s = args.value("--seed")) {
        try {
            size_t used = 0;
            if (s->empty() || !std::isdigit(static_cast<unsigned char>((*s)[0]))) throw std::invalid_argument(*s);
            seed = std::stoull(*s, &used);
            if (used != s->size()) throw std::invalid_argument(*s);
        } catch (const std::exception&) {
            throw UsageError("--seed '" + *s + "' is not a non-negative integer");
        }
    }
    const SimulatedBody body = args.has("--body") ? readSimulatedBody(*args.value("--body")) : SimulatedBody{};

    const Simulation sim = simulate(*script, body, seed);
    // Both files or neither: the truth is written first, so a failure to write the recording
    // leaves no recording that would seem to have a truth.
    if (auto truth = args.value("--truth")) writeFileAtomically(*truth, formatTruthJoints(sim.truth));
    writeRecording(out, sim.recording);
    std::printf("simulate %s: %zu samples over %.1f s written to %s\n", simScriptName(*script),
                sim.recording.frames.size(), sim.recording.frames.back().time, out.c_str());
    return 0;
}

}  // namespace fa
