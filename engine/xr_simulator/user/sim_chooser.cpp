// FITTED_AVATARS_SIM_CHOOSE (sim_pointing.h): the simulated user chooses an avatar on the
// session's chooser before its calibration, by pointing as a person would.
#include <algorithm>
#include <cstdlib>

#include "error.h"
#include "panel_layout.h"
#include "procedural_avatar.h"
#include "sim_pointing.h"
#include "text.h"

namespace fa::xrsim {
namespace {

// The reach to the entry and back, and how long the ray stays on it: the chooser's dwell and
// a margin for the frames the session takes to begin.
constexpr double kChooserReachSeconds = 0.4, kHoldSeconds = kChooserDwellSeconds + 0.6, kAfterSeconds = 0.3;

}  // namespace

std::optional<std::string> simChoice(const std::string& choose) {
    if (choose.empty()) return std::nullopt;
    const char* v = choose.c_str();
    const std::vector<std::string>& presets = presetNames();
    if (std::find(presets.begin(), presets.end(), std::string(v)) == presets.end()) {
        std::string list;
        for (const std::string& p : presets) list += (list.empty() ? "" : ", ") + p;
        throw InputError(std::string("FITTED_AVATARS_SIM_CHOOSE: '") + v + "' is not a preset (" + list + ")");
    }
    return std::string(v);
}

std::string prependChooserPointing(Playback& p, const std::string& preset) {
    constexpr int right = int(UserPath::RightHand), head = int(UserPath::Head);
    if (p.frames.empty() || !p.frames.front()[head] || !p.frames.front()[right])
        throw InputError("FITTED_AVATARS_SIM_CHOOSE: the playback's first frame lacks the HMD or the right controller");
    const std::vector<std::string>& presets = presetNames();
    const int entry = int(std::find(presets.begin(), presets.end(), preset) - presets.begin());
    if (entry >= kChooserEntryCount) throw InputError("FITTED_AVATARS_SIM_CHOOSE: '" + preset + "' has no entry");

    // The user stands as in the first frame, the trigger up; the session's panel stands beside
    // the mirror placed from that HMD pose (xr_session_scene.h).
    std::array<std::optional<SimSample>, kUserPathCount> still = p.frames.front();
    for (auto& s : still)
        if (s) s->trigger = false;
    const Pose hmd = still[head]->pose;
    const PanelPlacement panel = panelBesideMirror(hmd);
    const Vec3 hand = pointingHandBefore(hmd);
    const Pose rest = still[right]->pose;
    const Pose aimed = gripAimingAt(hand, panelPoint(panel, chooserEntry(entry).centre()), kSimAimInGrip);

    std::vector<std::array<std::optional<SimSample>, kUserPathCount>> before;
    auto emit = [&](const Pose& rightPose, int frames) {
        for (int i = 0; i < frames; ++i) {
            auto frame = still;
            frame[right] = SimSample{rightPose, false};
            before.push_back(frame);
        }
    };
    auto frames = [](double seconds) { return std::max(1, int(seconds * 1e9 / kFrameNs + 0.5)); };
    auto ease = [&](const Pose& from, const Pose& to) {
        const int n = frames(kChooserReachSeconds);
        for (int i = 1; i <= n; ++i) {
            const double s = double(i) / n, e = s * s * (3 - 2 * s);
            emit({glm::mix(from.position, to.position, e), glm::slerp(from.rotation, to.rotation, e)}, 1);
        }
    };
    emit(rest, frames(kAfterSeconds));
    ease(rest, aimed);
    emit(aimed, frames(kHoldSeconds));
    ease(aimed, rest);
    emit(rest, frames(kAfterSeconds));

    // Everything after it moves later by its length, as if the user had begun that much later.
    const std::int64_t shift = std::int64_t(before.size()) * kFrameNs;
    std::vector<std::int64_t> offsets;
    for (size_t i = 0; i < before.size(); ++i) offsets.push_back(std::int64_t(i) * kFrameNs);
    for (std::int64_t t : p.frameOffsetNs) offsets.push_back(t + shift);
    before.insert(before.end(), p.frames.begin(), p.frames.end());
    p.frames = std::move(before);
    p.frameOffsetNs = std::move(offsets);
    return formatText("FITTED_AVATARS_SIM_CHOOSE: first the simulated user points at %s on the avatar chooser for "
                      "%.1f s (%.1f s in all), then the rest, that much later",
                      preset.c_str(), kHoldSeconds, shift * 1e-9);
}

}  // namespace fa::xrsim
