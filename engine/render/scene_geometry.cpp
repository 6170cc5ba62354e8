#include "scene_geometry.h"

#include <cmath>
#include <initializer_list>
#include <numbers>

namespace fa::render {
namespace {

glm::vec3 f(const Vec3& v) { return glm::vec3(v); }

// a, b, c, d counter-clockwise seen from the side the normal points to.
void appendQuad(std::vector<SceneVertex>& out, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                const glm::vec4& colour) {
    const glm::vec3 n = glm::normalize(f(glm::cross(b - a, c - a)));
    for (const Vec3* p : {&a, &b, &c, &a, &c, &d}) out.push_back({f(*p), n, colour});
}

// One triangle wound counter-clockwise seen from outside `centre` (the solid it bounds).
void appendOutward(std::vector<SceneVertex>& out, const Vec3& centre, const Vec3 (&p)[3], const Vec3 (&n)[3],
                   const glm::vec4& colour) {
    const Vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    if (glm::length(face) < 1e-12) return;  // a pole's degenerate triangle
    const bool flip = glm::dot(face, (p[0] + p[1] + p[2]) / 3.0 - centre) < 0;
    for (int k : {0, flip ? 2 : 1, flip ? 1 : 2}) out.push_back({f(p[k]), f(n[k]), colour});
}

}  // namespace

glm::vec3 roleColour(BodyPart role) {
    switch (role) {
    case BodyPart::Head: return {0.95f, 0.80f, 0.15f};
    case BodyPart::LeftHand: return {0.90f, 0.10f, 0.08f};
    case BodyPart::RightHand: return {0.10f, 0.75f, 0.15f};
    case BodyPart::Root: return {0.55f, 0.20f, 0.85f};
    case BodyPart::LeftFoot: return {1.00f, 0.45f, 0.05f};
    case BodyPart::RightFoot: return {0.08f, 0.45f, 0.95f};
    }
    return {1, 1, 1};
}

void appendBox(std::vector<SceneVertex>& out, const Pose& pose, const Vec3& centre, const Vec3& h,
               const glm::vec3& colour) {
    auto corner = [&](double sx, double sy, double sz) {
        return transformPoint(pose, centre + Vec3(sx * h.x, sy * h.y, sz * h.z));
    };
    const glm::vec4 c(colour, 1.0f);
    appendQuad(out, corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), c);      // +Z
    appendQuad(out, corner(1, -1, -1), corner(-1, -1, -1), corner(-1, 1, -1), corner(1, 1, -1), c);  // -Z
    appendQuad(out, corner(1, -1, 1), corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), c);      // +X
    appendQuad(out, corner(-1, -1, -1), corner(-1, -1, 1), corner(-1, 1, 1), corner(-1, 1, -1), c);  // -X
    appendQuad(out, corner(-1, 1, 1), corner(1, 1, 1), corner(1, 1, -1), corner(-1, 1, -1), c);      // +Y
    appendQuad(out, corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1), c);  // -Y
}

void appendRoom(std::vector<SceneVertex>& out, const Room& room) {
    const Vec3 fwd = glm::normalize(Vec3(room.forward.x, 0, room.forward.z));
    const Vec3 right = glm::cross(fwd, Vec3(0, 1, 0));
    const Vec3 up(0, 1, 0);
    const Vec3 c(room.centre.x, 0.0, room.centre.z);
    const double hw = room.width / 2, hd = room.depth / 2;
    auto at = [&](double x, double y, double z) { return c + x * right + y * up + z * fwd; };
    // The floor, seen from above (alpha 0: the grid).
    appendQuad(out, at(-hw, 0, -hd), at(hw, 0, -hd), at(hw, 0, hd), at(-hw, 0, hd), glm::vec4(0.62f, 0.52f, 0.40f, 0.0f));
    const double H = room.height;
    const glm::vec4 front(0.78f, 0.80f, 0.83f, 1.0f), side(0.83f, 0.80f, 0.74f, 1.0f);
    // Walls facing in: ahead, behind, right and left of the room's forward.
    appendQuad(out, at(-hw, 0, hd), at(hw, 0, hd), at(hw, H, hd), at(-hw, H, hd), front);
    appendQuad(out, at(hw, 0, -hd), at(-hw, 0, -hd), at(-hw, H, -hd), at(hw, H, -hd), front);
    appendQuad(out, at(hw, 0, hd), at(hw, 0, -hd), at(hw, H, -hd), at(hw, H, hd), side);
    appendQuad(out, at(-hw, 0, -hd), at(-hw, 0, hd), at(-hw, H, hd), at(-hw, H, -hd), side);
    // Skirting boards, so the walls' foot reads in the mirror.
    const glm::vec3 skirting(0.35f, 0.30f, 0.27f);
    const Pose roomPose{c, glm::quatLookAtRH(fwd, up)};  // local -Z is the room's forward
    appendBox(out, roomPose, Vec3(0, 0.05, -hd + 0.01), Vec3(hw, 0.05, 0.01), skirting);
    appendBox(out, roomPose, Vec3(0, 0.05, hd - 0.01), Vec3(hw, 0.05, 0.01), skirting);
    appendBox(out, roomPose, Vec3(-hw + 0.01, 0.05, 0), Vec3(0.01, 0.05, hd), skirting);
    appendBox(out, roomPose, Vec3(hw - 0.01, 0.05, 0), Vec3(0.01, 0.05, hd), skirting);
}

void appendMirrorBody(std::vector<SceneVertex>& out, const Mirror& m) {
    // The mirror's frame of reference: local +Z out of the glass, +X the user's right.
    const Pose pose{m.centre, glm::quatLookAtRH(-m.normal, Vec3(0, 1, 0))};
    const glm::vec3 wood(0.28f, 0.18f, 0.10f);
    const double hw = m.width / 2, hh = m.height / 2, t = 0.04, back = 0.015;
    // Everything lies behind the glass's plane, so the reflection's clip plane drops it and
    // the glass hides its front.
    appendBox(out, pose, Vec3(0, 0, -back - 0.01), Vec3(hw + t, hh + t, 0.01), wood);           // back board
    appendBox(out, pose, Vec3(0, hh + t / 2, -0.002 - 0.01), Vec3(hw + t, t / 2, 0.01), wood);  // top
    appendBox(out, pose, Vec3(0, -hh - t / 2, -0.002 - 0.01), Vec3(hw + t, t / 2, 0.01), wood);
    appendBox(out, pose, Vec3(hw + t / 2, 0, -0.002 - 0.01), Vec3(t / 2, hh, 0.01), wood);
    appendBox(out, pose, Vec3(-hw - t / 2, 0, -0.002 - 0.01), Vec3(t / 2, hh, 0.01), wood);
    // Two feet, so it stands.
    for (double side : {-1.0, 1.0})
        appendBox(out, pose, Vec3(side * (hw - 0.1), -hh - t - 0.0, -0.15), Vec3(0.03, 0.02, 0.15), wood);
}

std::vector<SceneVertex> mirrorGlass(const Mirror& m) {
    std::vector<SceneVertex> out;
    const Vec3 r = m.right(), up(0, 1, 0);
    const double hw = m.width / 2, hh = m.height / 2;
    appendQuad(out, m.centre - hw * r - hh * up, m.centre + hw * r - hh * up, m.centre + hw * r + hh * up,
               m.centre - hw * r + hh * up, glm::vec4(0.85f, 0.92f, 1.0f, 0.08f));
    return out;
}

void appendDevice(std::vector<SceneVertex>& out, const DeviceModel& d) {
    const glm::vec3 c = roleColour(d.role);
    switch (d.role) {
    case BodyPart::Head:
        // The headset's body sits ahead of the eyes, the view centre.
        appendBox(out, d.pose, Vec3(0, 0.01, -0.07), Vec3(0.09, 0.055, 0.045), c);
        break;
    case BodyPart::LeftHand:
    case BodyPart::RightHand:
        // The grip along the hand, the ring ahead of it.
        appendBox(out, d.pose, Vec3(0, 0, 0.0), Vec3(0.02, 0.025, 0.06), c);
        appendBox(out, d.pose, Vec3(0, 0.01, -0.08), Vec3(0.04, 0.02, 0.025), c * 0.8f);
        break;
    default:
        appendBox(out, d.pose, Vec3(0.0), Vec3(0.045, 0.025, 0.045), c);
        break;
    }
}

void appendCapturedDot(std::vector<SceneVertex>& out, const Vec3& at, const glm::vec3& colour) {
    const double r = kCapturedDotRadius;
    for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
            for (double sz : {-1.0, 1.0}) {
                const Vec3 p[3] = {at + Vec3(sx * r, 0, 0), at + Vec3(0, sy * r, 0), at + Vec3(0, 0, sz * r)};
                const Vec3 n = glm::normalize(Vec3(sx, sy, sz));
                appendOutward(out, at, p, {n, n, n}, glm::vec4(colour, 1.0f));
            }
}

void appendSphereCentre(std::vector<SceneVertex>& out, const FittedSphere& s) {
    const Pose at{s.centre, Quat(1, 0, 0, 0)};
    const double h = kSphereCentreHalfSpan, t = 0.006;
    // Darker than the shell's colour, so the centre reads through the tinted shell.
    const glm::vec3 c = s.colour * 0.45f;
    appendBox(out, at, Vec3(0.0), Vec3(h, t, t), c);
    appendBox(out, at, Vec3(0.0), Vec3(t, h, t), c);
    appendBox(out, at, Vec3(0.0), Vec3(t, t, h), c);
}

void appendSphereShell(std::vector<SceneVertex>& out, const FittedSphere& s) {
    constexpr int kRings = 16, kSegments = 32;  // about 1.5 pixels of chord error at 300 pixels across
    auto direction = [](int ring, int segment) {
        const double theta = std::numbers::pi * ring / kRings, phi = 2 * std::numbers::pi * segment / kSegments;
        return Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    };
    const glm::vec4 colour(s.colour, kSphereShellAlpha);
    for (int i = 0; i < kRings; ++i)
        for (int j = 0; j < kSegments; ++j) {
            const Vec3 a = direction(i, j), b = direction(i + 1, j), c = direction(i + 1, j + 1),
                       d = direction(i, j + 1);
            auto at = [&](const Vec3& n) { return s.centre + s.radius * n; };
            appendOutward(out, s.centre, {at(a), at(b), at(c)}, {a, b, c}, colour);
            appendOutward(out, s.centre, {at(a), at(c), at(d)}, {a, c, d}, colour);
        }
}

}  // namespace fa::render
