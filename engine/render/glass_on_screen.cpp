#include "glass_on_screen.h"

#include <algorithm>
#include <array>

namespace fa::render {

glm::vec4 glassOnScreen(const Camera& camera, const Mirror& m) {
    const glm::dmat4 viewProjection = camera.viewProjection();
    const Vec3 r = m.right(), up(0, 1, 0);
    glm::dvec2 low(1.0), high(0.0);
    for (const double sx : {-0.5, 0.5})
        for (const double sy : {-0.5, 0.5}) {
            const glm::dvec4 clip = viewProjection * glm::dvec4(m.centre + sx * m.width * r + sy * m.height * up, 1.0);
            if (clip.w <= 1e-6) return glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
            // Clip space to the picture: x and y from -1..1 to 0..1 (the projection's Y flip
            // and Vulkan's downward framebuffer Y put -1 at the top).
            const glm::dvec2 at = 0.5 * (glm::dvec2(clip) / clip.w + 1.0);
            low = glm::min(low, at);
            high = glm::max(high, at);
        }
    return glm::vec4(glm::clamp(glm::dvec4(low, high), 0.0, 1.0));
}

glm::vec4 glassInsideOnScreen(const Camera& camera, const Mirror& m) {
    const glm::vec4 none(0.0f);
    if (camera.orthographic || glm::dot(mirrorPlane(m), glm::dvec4(camera.eye, 1.0)) <= 1e-3) return none;
    const glm::dmat4 viewProjection = camera.viewProjection();
    const Vec3 r = m.right(), up(0, 1, 0);
    // The corners in order around the outline, as fractions of the picture (an inside stays an
    // inside when the picture is stretched to its pixels).
    std::array<glm::dvec2, 4> at;
    const double sides[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    for (int i = 0; i < 4; ++i) {
        const glm::dvec4 clip =
            viewProjection * glm::dvec4(m.centre + sides[i][0] * m.width * r + sides[i][1] * m.height * up, 1.0);
        // The whole glass between the near and far planes: where the near plane cuts it (an
        // eye a few centimetres from it), the glass is not drawn there and hides nothing.
        // Depth is affine over the flat glass, so its corners tell.
        if (clip.w <= 1e-6 || clip.z < 1e-6 * clip.w || clip.z > clip.w) return none;
        at[i] = 0.5 * (glm::dvec2(clip) / clip.w + 1.0);
    }
    // The candidate: between the second and third of the corners' xs and of their ys, which for
    // an outline near upright is its inner rectangle; then checked, since a turned one is not.
    std::array<double, 4> xs{at[0].x, at[1].x, at[2].x, at[3].x}, ys{at[0].y, at[1].y, at[2].y, at[3].y};
    std::sort(xs.begin(), xs.end());
    std::sort(ys.begin(), ys.end());
    const glm::dvec2 low(xs[1], ys[1]), high(xs[2], ys[2]);
    if (!(high.x > low.x && high.y > low.y)) return none;
    // Inside a convex outline: on its inner side of each edge, or on the edge (where two
    // corners share an x or a y; recordArea's margin is inward). Which side is inner follows
    // from the corners' winding on screen.
    const glm::dvec2 d1 = at[1] - at[0], d2 = at[2] - at[0];
    const double winding = d1.x * d2.y - d1.y * d2.x > 0 ? 1.0 : -1.0;
    for (const glm::dvec2 p : {low, glm::dvec2(high.x, low.y), high, glm::dvec2(low.x, high.y)})
        for (int i = 0; i < 4; ++i) {
            const glm::dvec2 e = at[(i + 1) % 4] - at[i], q = p - at[i];
            if ((e.x * q.y - e.y * q.x) * winding < -1e-9 * glm::length(e)) return none;
        }
    return glm::vec4(glm::clamp(glm::dvec4(low, high), 0.0, 1.0));
}

}  // namespace fa::render
