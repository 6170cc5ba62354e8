// FITTED_AVATARS_SIM_SWAP: the simulator runtime handing roles to other devices mid-session, as
// SteamVR does when a controller is switched off and on (PRIOR-ART.md, users' complaint 1), so
// the tests can see the session keep each device (engine/xr/device_continuity.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "error.h"
#include "sim_playback.h"
#include "text.h"

namespace fa::xrsim {

std::vector<SimRoleSwap> parseSimRoleSwaps(const std::string& all) {
    std::vector<SimRoleSwap> out;
    if (all.empty()) return out;
    auto pathNamed = [](const std::string& name) -> std::optional<UserPath> {
        for (int part = 0; part < kBodyPartCount; ++part)
            if (name == bodyPartName(static_cast<BodyPart>(part))) return userPathOf(static_cast<BodyPart>(part));
        return std::nullopt;
    };
    size_t pos = 0;
    while (pos <= all.size()) {
        const size_t comma = std::min(all.find(',', pos), all.size());
        const std::string item = all.substr(pos, comma - pos);
        char a[32] = {}, b[32] = {};
        double start = 0;
        char extra = 0;
        const bool read = std::sscanf(item.c_str(), "%31[a-z_]:%31[a-z_]:%lf%c", a, b, &start, &extra) == 3 &&
                          std::isfinite(start) && start >= 0;
        const std::optional<UserPath> first = read ? pathNamed(a) : std::nullopt;
        const std::optional<UserPath> second = read ? pathNamed(b) : std::nullopt;
        // Only devices of one kind can trade roles: the two hands, or two of the trackers.
        const bool oneKind = first && second && *first != *second &&
                             ((isHand(*first) && isHand(*second)) || (isTracker(*first) && isTracker(*second)));
        if (!oneKind)
            throw InputError("FITTED_AVATARS_SIM_SWAP: '" + item +
                             "' is not ROLE:ROLE:START (two different roles of one kind: left_hand and right_hand, "
                             "or two of root, left_foot and right_foot; START seconds, not negative)");
        const SimRoleSwap swap{*first, *second, start};
        out.push_back(swap);
        pos = comma + 1;
    }
    return out;
}

std::string applyRoleSwaps(Playback& p, const std::vector<SimRoleSwap>& swaps) {
    std::string said;
    for (const SimRoleSwap& s : swaps) {
        const auto from = std::llround(s.start * 1e9);
        const int a = static_cast<int>(s.a), b = static_cast<int>(s.b);
        for (size_t f = 0; f < p.frames.size(); ++f)
            if (p.frameOffsetNs[f] >= from) std::swap(p.frames[f][a], p.frames[f][b]);
        said += formatText("%s%s and %s trade devices from %.2f s", said.empty() ? "" : "; ", userPathText(s.a),
                           userPathText(s.b), s.start);
    }
    return said;
}

}  // namespace fa::xrsim
