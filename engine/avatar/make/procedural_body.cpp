// make-avatar's anatomy: the primitives of each part of the body and the joints that move it.
// Sizes that no proportion names are those of a 1.75 m man times BodyLayout::scale.
#include <algorithm>
#include <cmath>

#include "procedural_body.h"

namespace fa::procedural {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Primitive cone(const Vec3& a, double ra, const Vec3& b, double rb, double blend, MaterialRule rule) {
    Primitive p;
    p.kind = Primitive::Cone;
    p.a = a, p.b = b, p.ra = ra, p.rb = rb, p.blend = blend, p.rule = rule;
    return p;
}

Primitive ellipsoid(const Vec3& centre, const Vec3& radii, double blend, MaterialRule rule) {
    Primitive p;
    p.kind = Primitive::Ellipsoid;
    p.a = centre, p.radii = radii, p.blend = blend, p.rule = rule;
    return p;
}

Primitive roundBox(const Vec3& centre, const Vec3& half, double rounding, double blend, MaterialRule rule) {
    Primitive p;
    p.kind = Primitive::RoundBox;
    p.a = centre, p.radii = half, p.ra = rounding, p.blend = blend, p.rule = rule;
    return p;
}

// What every part of the body is sized by.
struct Anatomy {
    const BodyLayout& L;
    const JointIndices& J;
    const AvatarProportions& P;  // L.p
    double s;                    // L.scale
    bool male;
};

using R = MaterialRule;

// Torso: pelvis, buttocks, belly, ribcage, chest, the slope of the trapezius. Its landmarks
// divide the span from the hip joints to the shoulder joints, so a long-legged body has a
// short torso of the same shape.
void addTorso(Group& g, const Anatomy& a) {
    const auto& [L, J, P, s, male] = a;
    g.torso = true;
    const double T0 = P.legLength, S = L.shoulderY - T0;
    const double halfDepth = 0.5 * P.torsoDepth;
    const double ribDepth = male ? halfDepth : halfDepth - 0.028 * s;  // a woman's depth has the bust
    g.primitives.push_back(ellipsoid(Vec3(0, T0 + 0.03 * S, 0.008 * s),
                                     Vec3(0.5 * P.pelvisWidth - 0.004 * s, 0.13 * s, (male ? 0.098 : 0.105) * s),
                                     0, R::TorsoCloth));
    for (double x : {-1.0, 1.0})
        g.primitives.push_back(ellipsoid(Vec3(x * 0.24 * P.pelvisWidth, T0 - 0.015 * s, (male ? 0.045 : 0.05) * s),
                                         Vec3(male ? 0.075 : 0.085, 0.095, male ? 0.068 : 0.075) * s, 0.03 * s,
                                         R::TorsoCloth));
    g.primitives.push_back(ellipsoid(Vec3(0, L.navelY + 0.02 * s, -0.014 * s),
                                     Vec3(0.5 * P.waistWidth, 0.30 * S, (male ? 0.098 : 0.088) * s), 0.07 * s,
                                     R::TorsoCloth));
    const double chestHalfWidth = std::max(0.46 * P.shoulderWidth, 0.5 * P.waistWidth + 0.01 * s);
    // The shoulder girdle: the upper chest and back out to the shoulder joints, which gives
    // the torso its breadth under the arms and carries the base of the neck.
    g.primitives.push_back(ellipsoid(Vec3(0, L.shoulderY - 0.015 * s, 0.004 * s),
                                     Vec3(0.5 * P.shoulderWidth, 0.075 * s, ribDepth - 0.02 * s), 0.06 * s,
                                     R::TorsoCloth));
    g.primitives.push_back(ellipsoid(Vec3(0, T0 + 0.72 * S, -0.004 * s), Vec3(chestHalfWidth, 0.31 * S, ribDepth),
                                     0.08 * s, R::TorsoCloth));
    for (double x : {-1.0, 1.0}) {
        if (male)
            g.primitives.push_back(ellipsoid(Vec3(x * 0.22 * P.shoulderWidth, T0 + 0.82 * S, -halfDepth + 0.05 * s),
                                             Vec3(0.075, 0.05, 0.04) * s, 0.03 * s, R::TorsoCloth));
        else
            g.primitives.push_back(ellipsoid(Vec3(x * 0.085 * s, T0 + 0.73 * S, -halfDepth + 0.052 * s),
                                             Vec3(0.062, 0.058, 0.055) * s, 0.03 * s, R::TorsoCloth));
    }
    for (const BodyLayout::Side& side : L.side)
        g.primitives.push_back(cone(Vec3(side.sign * 0.04 * s, L.neck.y - 0.02 * s, 0.02 * s), 0.04 * s,
                                    Vec3(side.sign * (0.5 * P.shoulderWidth - 0.025 * s), L.shoulderY + 0.015 * s,
                                         0.005 * s),
                                    0.032 * s, 0.035 * s, R::TorsoCloth));
    // The nape: the trapezius's upper fibres between the shoulders and the back of the neck.
    g.primitives.push_back(ellipsoid(Vec3(0, L.neck.y - 0.012 * s, 0.032 * s), Vec3(0.075, 0.05, 0.045) * s,
                                     0.04 * s, R::TorsoCloth));
    g.chain.add(J.hips, L.hips, 0);
    g.chain.add(J.spine, L.spine, 0.35 * (L.spine.y - L.hips.y));
    g.chain.add(J.spine1, L.spine1, 0.35 * (L.spine1.y - L.spine.y));
    g.chain.add(J.spine2, L.spine2, 0.35 * (L.spine2.y - L.spine1.y));
    g.chain.add(J.neck, L.neck, 0.02 * s);
    g.chain.end(L.head);
}

// Neck, leaning a little forward from its base to the skull.
void addNeck(Group& g, const Anatomy& a) {
    const auto& [L, J, P, s, male] = a;
    const double r = P.neckGirth / kTwoPi;
    g.primitives.push_back(
        cone(Vec3(0, L.neck.y - 0.04 * s, 0.008 * s), 1.08 * r, L.head + Vec3(0, 0.01 * s, -0.008 * s), r, 0, R::Skin));
    g.chain.add(J.spine2, L.neck - Vec3(0, 0.06 * s, 0), 0);
    g.chain.add(J.neck, L.neck, 0.025 * s);
    g.chain.add(J.head, L.head, 0.025 * s);
    g.chain.end(L.head + Vec3(0, 0.05 * s, 0));
}

// Head: cranium, jaw, chin, cheekbones, brow, nose, ears, eyes in their sockets, hair.
void addHead(Group& g, const Anatomy& a) {
    const auto& [L, J, P, s, male] = a;
    const double width = 0.68 * P.headHeight, depth = 0.86 * P.headHeight;
    const Vec3 eyeL = L.side[0].eye, eyeR = L.side[1].eye;
    const double eyeY = eyeL.y, eyeZ = eyeL.z, topToCentre = P.stature - L.headCentre.y;
    // The hair is a shell over the cranium, so the cranium stops short of the top by the
    // hair's thickness and the shell reaches the stature exactly.
    const double hair = (male ? 0.007 : 0.012) * s;
    g.primitives.push_back(ellipsoid(L.headCentre, Vec3(0.5 * width - hair, topToCentre - hair, 0.5 * depth - hair),
                                     0, R::Skin));
    g.primitives.push_back(ellipsoid(Vec3(0, L.chinY + 0.05 * s, eyeZ + 0.055 * s),
                                     Vec3(0.061, 0.05, 0.066) * s, 0.03 * s, R::Skin));
    g.primitives.push_back(ellipsoid(Vec3(0, L.chinY + 0.017 * s, eyeZ + 0.012 * s), Vec3(0.022, 0.018, 0.02) * s,
                                     0.02 * s, R::Skin));
    for (double x : {-1.0, 1.0}) {
        g.primitives.push_back(ellipsoid(Vec3(x * 0.042 * s, eyeY - 0.03 * s, eyeZ + 0.018 * s),
                                         Vec3(0.03, 0.024, 0.026) * s, 0.025 * s, R::Skin));
        g.primitives.push_back(ellipsoid(Vec3(x * (0.5 * width - 0.006 * s), eyeY - 0.018 * s, L.headCentre.z + 0.012 * s),
                                         Vec3(0.01, 0.027, 0.016) * s, 0.006 * s, R::Skin));
    }
    g.primitives.push_back(cone(Vec3(-0.04 * s, eyeY + 0.02 * s, eyeZ - 0.008 * s), 0.009 * s,
                                Vec3(0.04 * s, eyeY + 0.02 * s, eyeZ - 0.008 * s), 0.009 * s, 0.018 * s, R::Skin));
    g.primitives.push_back(cone(Vec3(0, eyeY - 0.004 * s, eyeZ - 0.019 * s), 0.0075 * s,
                                Vec3(0, eyeY - 0.044 * s, eyeZ - 0.036 * s), 0.0095 * s, 0.01 * s, R::Skin));
    g.primitives.push_back(ellipsoid(Vec3(0, eyeY - 0.048 * s, eyeZ - 0.027 * s), Vec3(0.016, 0.011, 0.012) * s,
                                     0.01 * s, R::Skin));
    // Lips, a little proud of the jaw.
    g.primitives.push_back(cone(Vec3(-0.02 * s, eyeY - 0.072 * s, eyeZ - 0.006 * s), 0.0075 * s,
                                Vec3(0.02 * s, eyeY - 0.072 * s, eyeZ - 0.006 * s), 0.0075 * s, 0.01 * s, R::Skin));
    for (const Vec3& eye : {eyeL, eyeR}) {
        // The socket is only a little wider than the eyeball, and the eyeball blends into
        // it: a crevice narrower than the 5 mm grid would fold the surface onto itself.
        Primitive socket = ellipsoid(eye, Vec3(0.0145 * s), 0.007 * s, R::Skin);
        socket.carve = true;
        g.primitives.push_back(socket);
    }
    for (const Vec3& eye : {eyeL, eyeR})
        g.primitives.push_back(ellipsoid(eye, Vec3(0.0125 * s), 0.008 * s, R::Eye));
    {
        // Short hair for the men, ending at a hairline over the brow, the temples and the
        // nape; a bob for the women, open over the face and down to the jaw.
        Primitive shell = ellipsoid(L.headCentre, Vec3(0.5 * width, topToCentre, 0.5 * depth), 0.006 * s, R::Dark);
        if (male) {
            shell.clipNormal = glm::normalize(Vec3(0, 1, 0.85));
            shell.clipOffset = glm::dot(shell.clipNormal, Vec3(0, eyeY + 0.048 * s, eyeZ));
        } else {
            shell.a.y -= 0.012 * s;
            shell.radii += Vec3(0.006 * s, 0.012 * s, 0.004 * s);
            shell.clipNormal = glm::normalize(Vec3(0, 0.35, 1));
            shell.clipOffset = glm::dot(shell.clipNormal, Vec3(0, eyeY + 0.03 * s, eyeZ + 0.03 * s));
        }
        shell.clipBlend = 0.006 * s;
        g.primitives.push_back(shell);
    }
    g.chain.add(J.head, L.head, 0);
    g.chain.end(L.headTop);
}

// Arm: deltoid, upper arm and biceps, forearm, tapering to the wrist.
void addArm(Group& g, const Anatomy& a, const BodyLayout::Side& side, const JointIndices::Side& js) {
    const auto& [L, J, P, s, male] = a;
    const Vec3 out(side.sign, 0, 0), up(0, 1, 0);
    const double rUpper = P.upperArmGirth / kTwoPi, rFore = P.forearmGirth / kTwoPi;
    const double rWrist = P.wristGirth / kTwoPi;
    const double rShoulder = std::min(0.045 * s, rUpper);  // the deltoid's H/40
    g.primitives.push_back(
        cone(side.shoulder, rShoulder, side.elbow, 0.78 * rUpper, 0, R::Sleeve));
    g.primitives.push_back(ellipsoid(side.shoulder + 0.025 * s * out + 0.01 * s * up,
                                     Vec3(0.075 * s, 0.05 * s, 0.054 * s), 0.03 * s, R::Sleeve));
    g.primitives.push_back(ellipsoid(side.shoulder + 0.5 * P.upperArmLength * out + Vec3(0, -0.002, -0.004) * s,
                                     Vec3(0.32 * P.upperArmLength, 0.94 * rUpper, rUpper), 0.035 * s,
                                     R::Sleeve));
    g.primitives.push_back(cone(side.elbow, 0.85 * rFore, side.wrist, rWrist, 0.015 * s, R::Sleeve));
    g.primitives.push_back(ellipsoid(side.elbow + 0.27 * P.forearmLength * out,
                                     Vec3(0.3 * P.forearmLength, 0.9 * rFore, rFore), 0.035 * s, R::Sleeve));
    g.chain.add(js.shoulder, side.clavicle, 0);
    g.chain.add(js.arm, side.shoulder, 0.045 * s);
    g.chain.add(js.foreArm, side.elbow, 0.04 * s);
    g.chain.add(js.hand, side.wrist, 0.022 * s);
    g.chain.end(side.wrist + 0.2 * s * out);
}

// Palm: a flattened box from the heel of the hand to the knuckles.
void addPalm(Group& g, const Anatomy& a, const BodyLayout::Side& side, const JointIndices::Side& js) {
    const auto& [L, J, P, s, male] = a;
    const Vec3 out(side.sign, 0, 0);
    const double HL = P.handLength, breadth = 0.47 * HL;
    const double thick = (male ? 0.0145 : 0.013) * s;
    g.primitives.push_back(roundBox(side.wrist + 0.33 * HL * out + Vec3(0, -0.002 * s, 0),
                                    Vec3(0.21 * HL, thick, 0.5 * breadth), 0.011 * s, 0, R::Skin));
    g.primitives.push_back(ellipsoid(side.wrist + 0.11 * HL * out + Vec3(0, -0.003 * s, 0),
                                     Vec3(0.09 * HL, thick, 0.37 * breadth), 0.015 * s, R::Skin));
    g.chain.add(js.hand, side.wrist, 0);
    g.chain.end(side.wrist + 0.5 * HL * out);
}

// Leg: thigh, knee and kneecap, shin and calf, down to the ankle.
void addLeg(Group& g, const Anatomy& a, const BodyLayout::Side& side, const JointIndices::Side& js) {
    const auto& [L, J, P, s, male] = a;
    const Vec3 up(0, 1, 0);
    const double rThigh = P.thighGirth / kTwoPi, rCalf = P.calfGirth / kTwoPi;
    const double rAnkle = P.ankleGirth / kTwoPi, rKnee = 0.05 * s;
    const double shin = side.knee.y - side.ankle.y, thigh = side.hip.y - side.knee.y;
    g.primitives.push_back(cone(side.hip + 0.02 * s * up, rThigh, side.knee + 0.02 * s * up, rKnee, 0,
                                R::LegCloth));
    g.primitives.push_back(ellipsoid(Vec3(side.hip.x, side.knee.y + 0.58 * thigh, -0.012 * s),
                                     Vec3(0.74 * rThigh, 0.36 * thigh, 0.78 * rThigh), 0.05 * s, R::LegCloth));
    g.primitives.push_back(ellipsoid(side.knee + Vec3(0, 0.004, -0.036) * s, Vec3(0.024, 0.028, 0.018) * s,
                                     0.02 * s, R::LegCloth));
    g.primitives.push_back(cone(side.knee, 0.94 * rKnee, side.ankle + 0.02 * s * up, rAnkle, 0.02 * s,
                                R::LegCloth));
    g.primitives.push_back(ellipsoid(Vec3(side.knee.x, side.knee.y - 0.3 * shin, 0.35 * rCalf),
                                     Vec3(0.88 * rCalf, 0.3 * shin, 0.8 * rCalf), 0.04 * s, R::LegCloth));
    g.chain.add(J.hips, Vec3(side.hip.x, L.hips.y, 0), 0);
    g.chain.add(js.upLeg, side.hip, 0.06 * s);
    g.chain.add(js.leg, side.knee, 0.045 * s);
    g.chain.add(js.foot, side.ankle, 0.03 * s);
    g.chain.end(Vec3(side.ankle.x, 0, 0));
}

// Foot: heel, instep, forefoot and toes, flat on the floor.
void addFoot(Group& g, const Anatomy& a, const BodyLayout::Side& side, const JointIndices::Side& js) {
    const auto& [L, J, P, s, male] = a;
    g.floorCut = true;
    const double FL = P.footLength, halfWidth = 0.19 * FL;
    const double x = side.ankle.x;
    g.primitives.push_back(ellipsoid(Vec3(x, 0.036 * s, side.heel.z - 0.034 * s), Vec3(0.032, 0.04, 0.036) * s, 0,
                                     R::Dark));
    g.primitives.push_back(ellipsoid(Vec3(x + side.sign * 0.002 * s, 0.042 * s, side.ankle.z - 0.035 * s),
                                     Vec3(0.85 * halfWidth, 0.045 * s, 0.34 * FL), 0.03 * s, R::Dark));
    g.primitives.push_back(ellipsoid(Vec3(x + side.sign * 0.006 * s, 0.022 * s, side.ball.z + 0.01 * s),
                                     Vec3(halfWidth, 0.024 * s, 0.2 * FL), 0.03 * s, R::Dark));
    const double toeHalf = 0.5 * (side.ball.z - side.toeTip.z) + 0.01 * s;
    g.primitives.push_back(ellipsoid(Vec3(x + side.sign * 0.004 * s, 0.016 * s, side.toeTip.z + toeHalf),
                                     Vec3(0.93 * halfWidth, 0.017 * s, toeHalf), 0.02 * s, R::Dark));
    g.chain.add(js.foot, side.heel + Vec3(0, 0.03 * s, 0), 0);
    g.chain.add(js.toeBase, side.ball, 0.02 * s);
    g.chain.end(side.toeTip);
}

// Fingers: three phalanges each, tapering, the tip at the finger's end joint; the thumb's
// first segment is the fleshy ball of the thumb.
void addFinger(Group& g, const Anatomy& a, const BodyLayout::Side& side, const JointIndices::Side& js, int f) {
    const auto& [L, J, P, s, male] = a;
    static constexpr double kFingerGirth[5] = {1.0, 1.0, 1.02, 0.95, 0.83};
    const auto& j = side.fingers[f];
    const double k = kFingerGirth[f] * (male ? 1.0 : 0.9) * s;
    const Vec3 tipDir = glm::normalize(j[3] - j[2]);
    double r[4] = {0.0095 * k, 0.0087 * k, 0.0079 * k, 0.0066 * k};
    if (f == 0) r[0] = 0.017 * k, r[1] = 0.0112 * k, r[2] = 0.0098 * k, r[3] = 0.0086 * k;
    g.primitives.push_back(cone(j[0], r[0], j[1], r[1], 0, R::Skin));
    g.primitives.push_back(cone(j[1], r[1], j[2], r[2], 0.004 * s, R::Skin));
    g.primitives.push_back(cone(j[2], r[2], j[3] - r[3] * tipDir, r[3], 0.004 * s, R::Skin));
    const Vec3 dir0 = glm::normalize(j[1] - j[0]);
    g.chain.add(js.hand, j[0] - 0.03 * s * dir0, 0);
    g.chain.add(js.fingers[f][0], j[0], (f == 0 ? 0.015 : 0.011) * s);
    g.chain.add(js.fingers[f][1], j[1], 0.008 * s);
    g.chain.add(js.fingers[f][2], j[2], 0.006 * s);
    g.chain.end(j[3]);
}

}  // namespace

Group& BodyShape::addGroup(double join, double sigma) {
    groups_.emplace_back();
    groups_.back().join = join;
    groups_.back().sigma = sigma;
    return groups_.back();
}

BodyShape::BodyShape(const BodyLayout& L, const JointIndices& J) : layout_(L), joints_(J) {
    const Anatomy a{L, J, L.p, L.scale, L.p.gender == BodyGender::Male};
    const double s = a.s;
    addTorso(addGroup(0, 0.015 * s), a);
    addNeck(addGroup(0.03 * s, 0.012 * s), a);
    addHead(addGroup(0.015 * s, 0.01 * s), a);
    for (int sd = 0; sd < 2; ++sd) {
        const BodyLayout::Side& side = L.side[sd];
        const JointIndices::Side& js = J.side[sd];
        addArm(addGroup(0.03 * s, 0.015 * s), a, side, js);
        addPalm(addGroup(0.014 * s, 0.006 * s), a, side, js);
        for (int f = 0; f < 5; ++f) addFinger(addGroup(0.005 * s, 0.003 * s), a, side, js, f);
        addLeg(addGroup(0.035 * s, 0.015 * s), a, side, js);
        addFoot(addGroup(0.02 * s, 0.01 * s), a, side, js);
    }
    findBounds();
}

// A box around each group and around the whole body.
void BodyShape::findBounds() {
    lo_ = Vec3(1e9), hi_ = Vec3(-1e9);
    for (Group& g : groups_) {
        // A smooth minimum of width k lies up to k/4 outside the plain union.
        g.lo = Vec3(1e9), g.hi = Vec3(-1e9);
        double bulge = 0.25 * g.join;
        for (const Primitive& p : g.primitives) {
            if (p.carve) continue;
            g.lo = glm::min(g.lo, p.lo());
            g.hi = glm::max(g.hi, p.hi());
            bulge += 0.25 * p.blend;
        }
        g.lo -= Vec3(bulge), g.hi += Vec3(bulge);
        if (g.floorCut) g.lo.y = std::max(g.lo.y, 0.0);
        lo_ = glm::min(lo_, g.lo);
        hi_ = glm::max(hi_, g.hi);
    }
}

}  // namespace fa::procedural
