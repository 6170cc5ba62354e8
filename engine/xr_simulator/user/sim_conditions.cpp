#include "sim_conditions.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "error.h"
#include "text.h"

namespace fa::xrsim {
namespace {

// The pose of the device with recording id `id` at frame `f`, or the last frame before it
// that has it.
Pose poseAt(const Playback& p, size_t f, const std::string& id) {
    for (int role = 0; role < kUserPathCount; ++role) {
        if (p.deviceIds[role] != id) continue;
        for (size_t g = f + 1; g-- > 0;)
            if (p.frames[g][role]) return p.frames[g][role]->pose;
    }
    throw InputError("simulator: device '" + id + "' is not tracked before the questionnaire's done");
}

}  // namespace

int simConditions(const std::string& conditions) {
    if (conditions.empty()) return 1;
    const char* v = conditions.c_str();
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    if (*end || n < 1 || n > 8)
        throw InputError(std::string("FITTED_AVATARS_SIM_CONDITIONS '") + v + "' is not a number of conditions 1..8");
    return static_cast<int>(n);
}

std::string appendLaterConditions(Playback& p, int conditions, const SimAnswers& answers, size_t doneClick,
                                  const SimulatedBody& body, std::uint64_t seed, bool play, std::uint64_t exerciseSeed) {
    size_t before = p.frames.size();
    for (int k = 2; k <= conditions; ++k) {
        const double zero = p.frameOffsetNs[doneClick] * 1e-9, after = p.frameOffsetNs.back() * 1e-9;
        SimExerciseFrames script = simExerciseScript(body, seed, play, exerciseSeed, zero, after,
                                                     [&](const std::string& id) { return poseAt(p, doneClick, id); });
        std::vector<int> roleOf;
        for (const std::string& id : script.ids) {
            const auto it = std::find(p.deviceIds.begin(), p.deviceIds.end(), id);
            if (it == p.deviceIds.end())
                throw InputError("simulator: the exercise stream's device " + id + " is not the playback's");
            roleOf.push_back(static_cast<int>(it - p.deviceIds.begin()));
        }
        for (const Frame& frame : script.frames) {
            auto& slots = p.frames.emplace_back();
            for (const DeviceSample& s : frame.samples) slots[roleOf[s.device]] = SimSample{s.pose, s.trigger};
            p.frameOffsetNs.push_back(std::max<std::int64_t>(p.frameOffsetNs.back() + 1, std::llround(frame.time * 1e9)));
        }
        const std::optional<PointingAppended> added =
            appendPointingFrom(p, answers, poseAt(p, doneClick, p.deviceIds[int(UserPath::Head)]));
        if (!added) throw InputError("simulator: the HMD or the right controller was never seen");
        doneClick = added->doneClick;
    }
    return formatText("FITTED_AVATARS_SIM_CONDITIONS: %d conditions, each from the previous questionnaire's done "
                      "(%zu frames more)",
                      conditions, p.frames.size() - before);
}

}  // namespace fa::xrsim
