#include "root_window.h"

#include <cmath>

namespace fa {

void RootWindow::addRoot(double time, const Pose& pose) {
    roots_.emplace_back(time, pose);
    // Keep what the oldest pending point (or the next one) still needs.
    const double oldest = pending_.empty() ? time : pending_.front().time;
    while (roots_.size() > 1 && roots_.front().first < oldest - half_ - 1e-9) roots_.pop_front();
}

void RootWindow::addPoint(double time, int which, const Vec3& stagePosition) {
    pending_.push_back({time, which, stagePosition});
}

// The mean position, and the normalised sum of the orientations taken on one hemisphere: for
// turns of a fraction of a degree the same as the rotations' mean to far below the noise.
Pose RootWindow::averageAround(double time, bool& out_any) const {
    Vec3 position(0.0);
    glm::dvec4 sum(0.0);
    int count = 0;
    const Quat* first = nullptr;
    for (const auto& [t, pose] : roots_) {
        if (std::abs(t - time) > half_ + 1e-9) continue;
        if (!first) first = &pose.rotation;
        const double sign = glm::dot(pose.rotation, *first) < 0 ? -1.0 : 1.0;
        position += pose.position;
        sum += sign * glm::dvec4(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
        ++count;
    }
    out_any = count > 0;
    if (!out_any) return Pose{};
    sum = glm::normalize(sum);
    return Pose{position / static_cast<double>(count), Quat(sum.x, sum.y, sum.z, sum.w)};
}

std::vector<RootWindow::Point> RootWindow::takeReady() {
    std::vector<Point> ready;
    if (roots_.empty()) return ready;
    const double latest = roots_.back().first;
    while (!pending_.empty() && pending_.front().time + half_ <= latest + 1e-9) {
        const Pending p = pending_.front();
        pending_.pop_front();
        bool any = false;
        const Pose root = averageAround(p.time, any);
        if (any) ready.push_back({p.time, p.which, inverseTransformPoint(root, p.position)});
    }
    return ready;
}

void RootWindow::clear() {
    roots_.clear();
    pending_.clear();
}

}  // namespace fa
