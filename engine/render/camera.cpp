#include "camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "clip_planes.h"

namespace fa::render {
namespace {

constexpr double kNear = kPerspectiveNear, kFar = kPerspectiveFar;

// GLM's projections put +Y up the picture; Vulkan's framebuffer +Y runs down it.
glm::dmat4 flipY(glm::dmat4 projection) {
    projection[1] *= -1.0;
    return projection;
}

Vec3 horizontal(const Vec3& v) {
    Vec3 h(v.x, 0.0, v.z);
    if (glm::length(h) < 1e-9) return Vec3(0, 0, -1);  // looking straight up or down: face -Z
    return glm::normalize(h);
}

}  // namespace

Camera poseCamera(const Pose& pose, double fov, double aspect) {
    Camera c;
    const glm::dmat4 world = glm::translate(glm::dmat4(1.0), pose.position) * glm::mat4_cast(pose.rotation);
    c.view = glm::inverse(world);
    c.projection = flipY(glm::perspectiveRH_ZO(fov, aspect, kNear, kFar));
    c.eye = pose.position;
    return c;
}

Camera frustumCamera(const Pose& pose, double tanLeft, double tanRight, double tanUp, double tanDown) {
    Camera c;
    const glm::dmat4 world = glm::translate(glm::dmat4(1.0), pose.position) * glm::mat4_cast(pose.rotation);
    c.view = glm::inverse(world);
    c.projection = flipY(glm::frustumRH_ZO(tanLeft * kNear, tanRight * kNear, tanDown * kNear, tanUp * kNear, kNear, kFar));
    c.eye = pose.position;
    return c;
}

Camera lookAtCamera(const Vec3& eye, const Vec3& target, double fov, double aspect) {
    Camera c;
    c.view = glm::lookAtRH(eye, target, Vec3(0, 1, 0));
    c.projection = flipY(glm::perspectiveRH_ZO(fov, aspect, kNear, kFar));
    c.eye = eye;
    return c;
}

Camera topCamera(const Vec3& centre, const Vec3& screenUp, double halfHeight, double aspect) {
    Camera c;
    const double height = 10.0;  // above the floor; anything in the room is below it
    c.eye = Vec3(centre.x, height, centre.z);
    c.view = glm::lookAtRH(c.eye, Vec3(centre.x, 0.0, centre.z), horizontal(screenUp));
    const double halfWidth = halfHeight * aspect;
    c.projection = flipY(glm::orthoRH_ZO(-halfWidth, halfWidth, -halfHeight, halfHeight, 0.1, height + 1.0));
    c.orthographic = true;
    return c;
}

glm::dvec3 projectToPixel(const Camera& camera, const Vec3& p, int width, int height) {
    const glm::dvec4 clip = camera.viewProjection() * glm::dvec4(p, 1.0);
    if (clip.w <= 0.0) return {0.0, 0.0, -1.0};
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * width, (ndc.y * 0.5 + 0.5) * height, ndc.z};
}

Mirror mirrorInFront(const Pose& facing, double distance, double width, double height, double bottom) {
    const Vec3 forward = horizontal(forwardOf(facing));
    Mirror m;
    m.centre = Vec3(facing.position.x, 0.0, facing.position.z) + distance * forward + Vec3(0, bottom + height / 2, 0);
    m.normal = -forward;
    m.width = width;
    m.height = height;
    return m;
}

glm::dmat4 reflectionAbout(const Mirror& mirror) {
    const Vec3 n = glm::normalize(mirror.normal);
    const glm::dmat3 r = glm::dmat3(1.0) - 2.0 * glm::outerProduct(n, n);
    glm::dmat4 m(r);
    m[3] = glm::dvec4(2.0 * glm::dot(n, mirror.centre) * n, 1.0);
    return m;
}

glm::dvec4 mirrorPlane(const Mirror& mirror) {
    const Vec3 n = glm::normalize(mirror.normal);
    return {n, -glm::dot(n, mirror.centre)};
}

Camera reflectedCamera(const Camera& camera, const Mirror& mirror) {
    Camera c = camera;
    c.view = camera.view * reflectionAbout(mirror);
    return c;
}

}  // namespace fa::render
