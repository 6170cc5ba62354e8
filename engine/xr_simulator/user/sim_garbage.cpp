// A device whose driver reports poses that are not numbers, yet says they are tracked: the
// session must take them as not tracked (xr_input.cpp), never put them into a recording or a
// fit.
#include <cmath>
#include <cstdlib>
#include <limits>

#include "sim_playback.h"
#include "simulation_outages.h"
#include "text.h"

namespace fa::xrsim {

std::string applyGarbagePoses(Playback& p, const std::string& garbage) {
    const std::vector<SimOutage> spans = parseSimOutages(garbage, "FITTED_AVATARS_SIM_GARBAGE");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::string said;
    for (const SimOutage& o : spans) {
        const int role = static_cast<int>(userPathOf(o.part));
        const auto from = std::llround(o.start * 1e9), to = std::llround((o.start + o.seconds) * 1e9);
        int spoilt = 0;
        for (size_t f = 0; f < p.frames.size(); ++f)
            if (p.frameOffsetNs[f] >= from && p.frameOffsetNs[f] < to && p.frames[f][role]) {
                p.frames[f][role]->pose = Pose{Vec3(nan), Quat(nan, nan, nan, nan)};
                ++spoilt;
            }
        said += formatText("%s%s reports poses that are not numbers from %.2f s to %.2f s (%d frames)",
                           said.empty() ? "" : "; ", userPathText(static_cast<UserPath>(role)), o.start,
                           o.start + o.seconds, spoilt);
    }
    return said;
}

}  // namespace fa::xrsim
