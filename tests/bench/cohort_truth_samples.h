#pragma once
// What the tools that split an error with the simulator's truth share (cohort-shoulder-split,
// cohort-neck-split): one person's take with the truth at each of its samples, and which of
// the recording's devices each role is.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cohort.h"

namespace fa::bench {

// The flags both tools take: --half tuning|testing, --people N (a style), --worst K (rows printed).
struct SplitFlags {
    cohort::Half half = cohort::Half::Tuning;
    int people = 6;
    int worst;
    // Takes argv[i] and the value after it where it is one of the three: whether it was.
    bool read(int argc, char** argv, int& i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return false;
        if (a == "--half") half = std::string(argv[++i]) == "testing" ? cohort::Half::Testing : cohort::Half::Tuning;
        else if (a == "--people") people = std::atoi(argv[++i]);
        else if (a == "--worst") worst = std::atoi(argv[++i]);
        else return false;
        return true;
    }
};

// The truth at one sample of a take: the joints, and the devices without their noise.
struct TruthSample {
    double t = 0;
    cohort::Joints joints;
    PerBodyPart<Pose> clean;
};

// Person `seed` doing `style`, its truth at each sample appended to `samples`.
inline cohort::Take recordWithTruth(const cohort::Style& style, std::uint64_t seed, std::vector<TruthSample>& samples) {
    return cohort::record(cohort::drawPerson(seed), style, seed,
                          [&](double t, const cohort::Joints& j, const PerBodyPart<Pose>& d) { samples.push_back({t, j, d}); });
}

// The index in the take's recording of each role's device, -1 where none has it.
inline PerBodyPart<int> devicesByRole(const cohort::Take& take) {
    PerBodyPart<int> device{};
    for (int part = 0; part < kBodyPartCount; ++part) {
        device[part] = -1;
        for (size_t d = 0; d < take.recording.devices.size(); ++d)
            if (take.recording.devices[d].id == take.truth.roles[part]) device[part] = static_cast<int>(d);
    }
    return device;
}

}  // namespace fa::bench
