// Tracking artefacts: per-axis jitter, small orientation jitter, a slow drift per device
// (two sines with periods of 20-60 s per axis), jumps (a Lighthouse reflection: the device
// teleports for a few samples, then returns) and dropouts (no rows for a few samples), both
// scheduled explicitly or drawn at random as a Poisson process.
#include "cohort_internal.h"

namespace fa::cohort::detail {

namespace {

constexpr double kHorizonSeconds = 900.0;  // random artefacts are drawn this far ahead

}  // namespace

ArtefactModel::ArtefactModel(const Style& style, std::uint64_t seed)
    : rng_(seed ^ 0x6172746566616374ull) {
    for (int part = 0; part < kBodyPartCount; ++part) {
        Drift& d = drift_[part];
        for (int k = 0; k < 2; ++k) {
            for (int axis = 0; axis < 3; ++axis) {
                d.amplitude[k][axis] = style.driftMm * 1e-3 * rng_.uniform(0.3, 0.7);
                d.hz[k][axis] = 1.0 / rng_.uniform(20.0, 60.0);
                d.phase[k][axis] = rng_.uniform(0.0, 2.0 * kPi);
            }
        }
        jitter_[part] = style.jitterMm * 1e-3 * rng_.uniform(0.8, 1.2);
    }
    orientationJitter_ = radians(style.orientationJitterDeg);

    for (const Artefact& a : style.artefacts) {
        Event e{a.kind, a.part, std::max(0.0, a.time), a.anchor == ArtefactAnchor::Time,
                a.anchor, std::max(1, a.samples), Vec3(0.0), false};
        const Vec3 dir = glm::length(a.direction) > 1e-9 ? glm::normalize(a.direction)
                                                         : rng_.unitVector();
        e.offset = a.kind == ArtefactKind::Jump ? a.jumpMetres * dir : Vec3(0.0);
        events_.push_back(e);
    }
    // Random ones: exponential gaps, any device.
    const auto draw = [&](ArtefactKind kind, double perMinute) {
        if (perMinute <= 0) return;
        const double rate = perMinute / 60.0;
        double t = 0;
        for (;;) {
            t += -std::log(std::max(rng_.uniform(), 1e-12)) / rate;
            if (t > kHorizonSeconds) break;
            const auto part = static_cast<BodyPart>(rng_.integer(0, kBodyPartCount - 1));
            const bool jump = kind == ArtefactKind::Jump;
            Event e{kind, part, t, true, ArtefactAnchor::Time,
                    jump ? rng_.integer(1, 5) : rng_.integer(1, 15),
                    jump ? rng_.uniform(0.05, 0.40) * rng_.unitVector() : Vec3(0.0), true};
            events_.push_back(e);
        }
    };
    draw(ArtefactKind::Jump, style.jumpsPerMinute);
    draw(ArtefactKind::Dropout, style.dropoutsPerMinute);
}

void ArtefactModel::notePress(ArtefactAnchor anchor, double time) {
    for (Event& e : events_) {
        if (e.resolved || e.anchor != anchor) continue;
        e.time += time;
        e.resolved = true;
    }
}

void ArtefactModel::beginSample(int sampleIndex, double time, bool nearPress) {
    for (Event& e : events_) {
        if (!e.resolved || e.skipped || e.startIndex >= 0 || e.time > time) continue;
        if (e.random && nearPress) {
            e.skipped = true;  // a press belongs to the flow; random trouble stays away from it
            continue;
        }
        e.startIndex = sampleIndex;
    }
}

const ArtefactModel::Event* ArtefactModel::activeAt(BodyPart part, int sampleIndex) const {
    for (const Event& e : events_) {
        if (e.part == part && e.startIndex >= 0 && sampleIndex >= e.startIndex &&
            sampleIndex < e.startIndex + e.samples)
            return &e;
    }
    return nullptr;
}

bool ArtefactModel::apply(BodyPart part, int sampleIndex, double time, Pose& pose) {
    const int p = index(part);
    const Drift& d = drift_[p];
    Vec3 drift(0.0);
    for (int k = 0; k < 2; ++k)
        for (int axis = 0; axis < 3; ++axis)
            drift[axis] += d.amplitude[k][axis] *
                           std::sin(2.0 * kPi * d.hz[k][axis] * time + d.phase[k][axis]);
    const Vec3 noise(rng_.normal(), rng_.normal(), rng_.normal());
    const Vec3 turn(rng_.normal(), rng_.normal(), rng_.normal());
    pose.position += drift + jitter_[p] * noise;
    const Vec3 half = 0.5 * orientationJitter_ * turn;
    pose.rotation = glm::normalize(glm::normalize(Quat(1.0, half.x, half.y, half.z)) * pose.rotation);
    if (const Event* e = activeAt(part, sampleIndex)) {
        if (e->kind == ArtefactKind::Dropout) return false;
        pose.position += e->offset;
    }
    return true;
}

}  // namespace fa::cohort::detail
