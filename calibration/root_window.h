#pragma once
// The root tracker's frame for the leg swings (2c), averaged over a short window. A foot's
// position in the root tracker's frame carries the root tracker's orientation noise times the
// leg's length: a tenth of a degree is 1.5 mm at the foot, more than the trackers' own
// position noise, and it is what limits how soon the hip's centre is known. The pelvis turns
// slowly next to the sample rate (a swing is about a second), so the root tracker's pose
// averaged over a window of a tenth of a second around each foot sample moves by a fraction of
// a millimetre from the pelvis's own motion and keeps a third of the noise. Each foot point
// waits until the root samples after it have come in: the points come out half a window late.
#include <deque>
#include <vector>

#include "pose.h"

namespace fa {

class RootWindow {
public:
    // halfWindowSeconds: root samples within this of a point's time are averaged; 0 takes the
    // root sample at the point's time alone.
    explicit RootWindow(double halfWindowSeconds) : half_(halfWindowSeconds) {}

    struct Point {
        double time = 0;   // seconds, the sample's
        int which = 0;     // what addPoint was told (a foot)
        Vec3 inRoot{0.0};  // metres, in the averaged root frame
    };

    // Samples in time order (a root sample and the points of the same frame: root first).
    void addRoot(double time, const Pose& pose);
    void addPoint(double time, int which, const Vec3& stagePosition);
    // The points whose window has passed (a root sample later than time + half has come), in
    // the root frame averaged over the window, oldest first. A point with no root sample within
    // the window (the root tracker lost) is dropped.
    std::vector<Point> takeReady();
    void clear();

private:
    Pose averageAround(double time, bool& out_any) const;

    double half_;
    std::deque<std::pair<double, Pose>> roots_;
    struct Pending {
        double time;
        int which;
        Vec3 position;
    };
    std::deque<Pending> pending_;
};

}  // namespace fa
