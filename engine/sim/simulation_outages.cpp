#include "simulation_outages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "error.h"

namespace fa {

std::vector<SimOutage> parseSimOutages(const std::string& all, const std::string& variable) {
    std::vector<SimOutage> out;
    if (all.empty()) return out;
    size_t pos = 0;
    while (pos <= all.size()) {
        const size_t comma = std::min(all.find(',', pos), all.size());
        const std::string item = all.substr(pos, comma - pos);
        char role[32] = {};
        double start = 0, seconds = 0;
        char extra = 0;
        bool ok = std::sscanf(item.c_str(), "%31[a-z_]:%lf:%lf%c", role, &start, &seconds, &extra) == 3 &&
                  std::isfinite(start) && std::isfinite(seconds) && start >= 0 && seconds > 0;
        SimOutage o;
        bool known = false;
        for (int part = 0; part < kBodyPartCount && ok; ++part)
            if (std::string(role) == bodyPartName(static_cast<BodyPart>(part))) {
                o.part = static_cast<BodyPart>(part);
                known = true;
            }
        if (!ok || !known)
            throw InputError(variable + ": '" + item +
                             "' is not ROLE:START:SECONDS (ROLE head, left_hand, right_hand, root, left_foot or "
                             "right_foot; seconds positive)");
        o.start = start;
        o.seconds = seconds;
        out.push_back(o);
        pos = comma + 1;
    }
    return out;
}

}  // namespace fa
