#include "xr_chooser.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "avatar_source.h"
#include "panel_layout.h"
#include "procedural_avatar.h"

namespace fa {

HeadsetAvatarChooser::HeadsetAvatarChooser(std::string current, bool meshes)
    : name_(std::move(current)), meshes_(meshes) {
    if (entries().size() != size_t(kChooserEntryCount))
        throw std::logic_error("the headset chooser lays out " + std::to_string(kChooserEntryCount) + " presets, not " +
                               std::to_string(entries().size()));
}

HeadsetAvatarChooser::~HeadsetAvatarChooser() {
    if (build_.valid()) build_.wait();
}

const std::vector<std::string>& HeadsetAvatarChooser::entries() { return presetNames(); }

double HeadsetAvatarChooser::dwellFraction() const {
    return hovered_ < 0 ? 0.0 : std::clamp(dwell_ / kChooserDwellSeconds, 0.0, 1.0);
}

void HeadsetAvatarChooser::point(std::optional<glm::dvec2> mouse, double dt) {
    if (!open_) return;
    int now = -1;
    if (mouse)
        for (int e = 0; e < kChooserEntryCount; ++e)
            if (chooserEntry(e).contains(*mouse)) now = e;
    if (now != hovered_) {
        // A new entry (or none): its dwell counts from here; one held on stays fired.
        hovered_ = now;
        dwell_ = 0;
        fired_ = false;
        return;
    }
    if (hovered_ < 0 || fired_) return;
    dwell_ += std::max(dt, 0.0);
    if (dwell_ < kChooserDwellSeconds || !building_.empty()) return;  // one build at a time: keep counting
    fired_ = true;
    const std::string& chosen = entries()[hovered_];
    if (chosen == name_) return;
    building_ = chosen;
    error_.clear();
    const bool meshes = meshes_;
    build_ = std::async(std::launch::async, [chosen, meshes] {
        if (meshes) return resolveAvatar(chosen);
        Avatar skeletonOnly;
        skeletonOnly.name = chosen;
        skeletonOnly.skeleton = resolveAvatarSkeleton(chosen);
        return skeletonOnly;
    });
}

bool HeadsetAvatarChooser::finishBuild() {
    if (!build_.valid() || build_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
    const std::string name = building_;
    building_.clear();
    try {
        built_ = build_.get();
    } catch (const std::exception& e) {
        error_ = name + " could not be made: " + e.what();
        return false;
    }
    name_ = name;
    return true;
}

void HeadsetAvatarChooser::waitForBuild() {
    if (build_.valid()) build_.wait();
}

Avatar HeadsetAvatarChooser::takeAvatar() {
    if (!built_) throw std::logic_error("HeadsetAvatarChooser::takeAvatar with no avatar built");
    Avatar a = std::move(*built_);
    built_.reset();
    return a;
}

}  // namespace fa
