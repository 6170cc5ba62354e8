#pragma once
// Recordings edited the way tracking spoils them, for the glitch tests and cohort-accuracy
// --glitch: a device made to jump for some samples, and the index of a device by its id.
#include <string>

#include "recording.h"

namespace fa::bench {

inline int deviceWithId(const Recording& r, const std::string& id) {
    for (size_t d = 0; d < r.devices.size(); ++d)
        if (r.devices[d].id == id) return static_cast<int>(d);
    return -1;
}

// `device` moved by `offset` in `samples` of its rows, from the first at or after `time`.
inline Recording withJump(Recording r, int device, double time, int samples, const Vec3& offset) {
    for (Frame& f : r.frames) {
        if (f.time < time || samples == 0) continue;
        for (DeviceSample& s : f.samples)
            if (s.device == device) {
                s.pose.position += offset;
                --samples;
            }
    }
    return r;
}

}  // namespace fa::bench
