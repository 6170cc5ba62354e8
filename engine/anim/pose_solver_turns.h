#pragma once
// The spine's turns (pose_solver.cpp, §3.2.2): each spine joint turns by its share (1, 1/2 or
// 1/3) of the shortest arc that takes the avatar's head centre toward the user's, seen from the
// joint. The spine's nine turns a frame are one serial chain, each waiting on the last, so a
// turn is made with as few square roots and divisions after the last one as the geometry
// allows: one division and one square root, side by side, and no trigonometry.
#include <cmath>

#include "pose.h"

namespace fa::spine {

// A turn about the origin, in two forms: for vectors, v' = v + s0 (c x v) + s1 c x (c x v)
// (Rodrigues' formula with the axis left unnormalised, so that c x v can be formed before the
// angle is known); for joint rotations, the unit quaternion q.
struct Turn {
    Vec3 c{0.0};
    double s0 = 0, s1 = 0;
    Quat q{1, 0, 0, 0};
    Vec3 apply(const Vec3& v) const {
        const Vec3 cv = glm::cross(c, v);
        return v + s0 * cv + s1 * glm::cross(c, cv);
    }
};

// q^t for a unit q with w >= 0 (what shortestArc gives): the same axis, t times the angle.
// The exact route, for turns the polynomials below do not cover.
Quat fractionOf(const Quat& q, double t);

namespace detail {
// The shares' coefficients, lowest power first, of polynomials in z = sin^2(theta) on
// [0, 1/4] (theta, the full arc, up to 30 degrees; Chebyshev fits made with mpmath, at most
// 6e-12 off in double): for the share t,
//   G_t(z) = sin(t theta) / sin(theta) and F_t(z) = (1 - cos(t theta)) / sin^2(theta),
// both even in theta, so smooth in sin^2(theta) until theta = 90 degrees.
inline constexpr double kG2[10] = {0.49999999999998196, 0.062500000014422172, 0.02734374810690679, 0.016113377156605088,
                            0.010907581832098587, 0.0080446780958607061, 0.0058863505851889019, 0.0066432809073205396,
                            -0.001006956617037316, 0.011363452762691552};
inline constexpr double kG3[10] = {0.33333333333331866, 0.049382716061121948, 0.021947872258805547, 0.013006225501709693,
                            0.0088293385573837199, 0.006523228741297708, 0.00477782905005963, 0.0053998677288072021,
                            -0.00082350811786873347, 0.0092466292628402419};
inline constexpr double kF[3][10] = {
    {0.49999999999995132, 0.12500000003890416, 0.062499994893445862, 0.039062758694446156, 0.027337135556484343,
     0.020604150263093007, 0.015269553682810915, 0.01757208934320385, -0.0028968507498523827, 0.030516089141160253},
    {0.12499999999998306, 0.03906250001353629, 0.02050781072324143, 0.013092131023734355, 0.009271227724869633,
     0.00704135450349435, 0.0052415060689540265, 0.0060729949518778274, -0.0010292654724672232, 0.010601473829652255},
    {0.055555555555547594, 0.018004115232699635, 0.0095355120440414314, 0.0061110952012776729, 0.0043370114675336672,
     0.0032985357769649533, 0.0024574033087606138, 0.0028508191745216472, -0.000485613225155599,
     0.0049813832475842793}};
// The turn's quaternion from the same z, so that it needs no square root or division of its own
// (which would share the divider with the next turn's, on the chain): with phi = t theta,
//   W_t(z) = cos(phi / 2) and H_t(z) = sin(phi / 2) / sin(theta),
// the quaternion being (W_t, c H_t / L). By share index (1, 1/2, 1/3), made the same way
// (mpmath's chebyfit, degree 9; at most 2.5e-14 off in double, checked on 2001 points).
inline constexpr double kW[3][10] = {
    {1.0000000000000193, -0.12500000001541023, -0.03906249797714921, -0.020507914986259913,
     -0.01308942018525381, -0.009311709579512432, -0.0066733376431052675, -0.0073121064263079825,
     0.0009670462631256234, -0.012222576814598096},
    {1.000000000000005, -0.03125000000415174, -0.010253905705015812, -0.00544741530642717,
     -0.003495106335210092, -0.0024937695652613883, -0.0017901351222571122, -0.001965766166360721,
     0.0002626553501398932, -0.003291404217770428},
    {1.0000000000000024, -0.013888888890759326, -0.004597479178342845, -0.002447744539979728,
     -0.0015720098099979484, -0.0011222486511450044, -0.0008058439257991624, -0.0008852629349221029,
     0.00011850767854034343, -0.0014827111297144834}};
inline constexpr double kH[3][10] = {
    {0.49999999999998196, 0.06250000001442217, 0.02734374810690679, 0.016113377156605088,
     0.010907581832098587, 0.008044678095860706, 0.005886350585188902, 0.0066432809073205396,
     -0.001006956617037316, 0.011363452762691552},
    {0.24999999999998826, 0.03906250000938241, 0.017456053455941763, 0.010364594862840176,
     0.007043047795845127, 0.005206654534428977, 0.0038148483581130705, 0.00431365501672245,
     -0.0006592601119372416, 0.007389431805853575},
    {0.1666666666666585, 0.02700617284604072, 0.012115268346649687, 0.007203500474380442,
     0.00489846246352391, 0.0036228150842118234, 0.0026550465573940423, 0.0030032693546717436,
     -0.00045969157559652886, 0.005146096984360442}};
inline constexpr double kPolynomialLimit = 0.25;  // sin^2 of the largest full arc the polynomials cover

// Estrin's scheme: the powers and pairs side by side, four products deep instead of nine.
inline double polynomial(const double (&k)[10], double z) {
    const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    const double p01 = k[0] + k[1] * z, p23 = k[2] + k[3] * z, p45 = k[4] + k[5] * z, p67 = k[6] + k[7] * z;
    const double p89 = k[8] + k[9] * z;
    return (p01 + p23 * z2) + (p45 + p67 * z2) * z4 + p89 * z8;
}

}  // namespace detail

// The turn by `share` (1, 1/2 or 1/3; shareIndex 0, 1, 2 for 1, 1/2, 1/3) of the shortest arc
// from direction a to direction b (neither zero). Inline: its caller's vectors wait on it.
inline Turn shareOfArc(const Vec3& a, const Vec3& b, int shareIndex) {
    // With theta the angle from a to b and L = |a||b|: c = a x b has length L sin(theta), and
    // the turn by phi = t theta about c is v + (sin(phi) / |c|) c x v
    // + ((1 - cos(phi)) / |c|^2) c x (c x v), that is s0 = G_t / L and s1 = F_t / L^2, with
    // sin^2(theta) = |c|^2 / L^2. Only 1 / L^2 (a division) and its square root are waited for.
    Turn turn;
    turn.c = glm::cross(a, b);
    const double ab = glm::dot(a, b);
    const double inverseL2 = 1.0 / (glm::dot(a, a) * glm::dot(b, b));
    const double z = glm::dot(turn.c, turn.c) * inverseL2;
    if (ab > 0.0 && z <= detail::kPolynomialLimit) {
        const double inverseL = std::sqrt(inverseL2);
        turn.s0 = (shareIndex == 0 ? 1.0 : detail::polynomial(shareIndex == 1 ? detail::kG2 : detail::kG3, z)) * inverseL;
        turn.s1 = detail::polynomial(detail::kF[shareIndex], z) * inverseL2;
        // The quaternion (cos(phi / 2), c h), h = H_t / L, off the chain and with no square root
        // or division to queue behind the next turn's.
        const double h = detail::polynomial(detail::kH[shareIndex], z) * inverseL;
        turn.q = Quat(detail::polynomial(detail::kW[shareIndex], z), turn.c.x * h, turn.c.y * h, turn.c.z * h);
        return turn;
    }
    // Wider turns (a user folded over, extreme device poses): the exact route; the quaternion
    // (w, u) turns v to v + 2w (u x v) + 2 u x (u x v).
    const double shares[3] = {1.0, 1.0 / 2.0, 1.0 / 3.0};
    turn.q = fractionOf(shortestArc(a, b), shares[shareIndex]);
    turn.c = Vec3(turn.q.x, turn.q.y, turn.q.z);
    turn.s0 = 2.0 * turn.q.w;
    turn.s1 = 2.0;
    return turn;
}


}  // namespace fa::spine
