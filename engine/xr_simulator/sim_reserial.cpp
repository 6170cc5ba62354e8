// FITTED_AVATARS_SIM_RESERIAL=ROLE:START:SECONDS[,...]: a tracker lost for SECONDS from START
// and found again under a new serial, as when a user swaps a puck whose battery ran out for
// a spare and gives it the same role (SteamVR's Manage Trackers). While it is lost it has no
// rows, as a dropout; when it is back the runtime says so with a new
// XrEventDataViveTrackerConnectedHTCX whose persistent path is the new device's, and
// xrEnumerateViveTrackerPathsHTCX lists that path from then on. Controllers have no serial in
// OpenXR's paths, so only the three trackers' roles may be named.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "error.h"
#include "sim_functions.h"
#include "sim_playback.h"
#include "simulation_outages.h"
#include "text.h"

namespace fa::xrsim {

std::string applyReserials(Playback& p, const std::string& reserial) {
    const std::vector<SimOutage> spans = parseSimOutages(reserial, "FITTED_AVATARS_SIM_RESERIAL");
    std::string said;
    for (const SimOutage& o : spans) {
        const int role = static_cast<int>(userPathOf(o.part));
        if (role < static_cast<int>(UserPath::Waist))
            throw InputError("simulator: FITTED_AVATARS_SIM_RESERIAL: " + std::string(bodyPartName(o.part)) +
                             " is not a tracker's role (root, left_foot, right_foot): a controller has no serial in "
                             "OpenXR's paths");
        const auto from = std::llround(o.start * 1e9), to = std::llround((o.start + o.seconds) * 1e9);
        int back = -1;
        for (size_t f = 0; f < p.frames.size(); ++f) {
            if (p.frameOffsetNs[f] >= from && p.frameOffsetNs[f] < to) p.frames[f][role].reset();
            if (back < 0 && p.frameOffsetNs[f] >= to) back = static_cast<int>(f);
        }
        if (back >= 0) p.reconnects.push_back({role, back});
        said += formatText("%s%s lost from %.2f s and found again as a new device at %.2f s", said.empty() ? "" : "; ",
                           userPathText(static_cast<UserPath>(role)), o.start, o.start + o.seconds);
    }
    std::sort(p.reconnects.begin(), p.reconnects.end(),
              [](const SimReconnect& a, const SimReconnect& b) { return a.frame < b.frame; });
    return said;
}

void announceReconnects(Session& s) {
    Instance& instance = *s.instance;
    if (!instance.trackersEnabled || s.currentFrame < 0) return;
    const auto& reconnects = instance.playback->reconnects;
    for (; s.reconnectsAnnounced < reconnects.size(); ++s.reconnectsAnnounced) {
        const SimReconnect& r = reconnects[s.reconnectsAnnounced];
        if (s.currentFrame < r.frame) return;
        XrViveTrackerPathsHTCX& paths = instance.trackerPaths[r.role - static_cast<int>(UserPath::Waist)];
        paths.persistentPath = instance.path(instance.paths[paths.persistentPath] + "_spare");
        XrEventDataViveTrackerConnectedHTCX event{XR_TYPE_EVENT_DATA_VIVE_TRACKER_CONNECTED_HTCX};
        event.paths = &paths;
        instance.queue(&event, sizeof event);
    }
}

}  // namespace fa::xrsim
