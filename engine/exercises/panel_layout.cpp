#include "panel_layout.h"

#include <cmath>
#include <stdexcept>

namespace fa {

PanelPlacement panelBesideMirror(const Pose& facing) {
    Vec3 forward = forwardOf(facing);
    forward.y = 0;
    // Looking straight up or down the HMD has no horizontal facing: face -Z, as the mirror does.
    forward = glm::length(forward) < 1e-6 ? Vec3(0, 0, -1) : glm::normalize(forward);
    const Vec3 userRight(-forward.z, 0, forward.x);
    const Vec3 floorPoint(facing.position.x, 0, facing.position.z);
    PanelPlacement p;
    p.centre = floorPoint + kPanelAheadMetres * forward - kPanelLeftMetres * userRight +
               Vec3(0, kPanelCentreHeightMetres, 0);
    // Turned to face the user's floor point, upright.
    Vec3 toUser = floorPoint - p.centre;
    toUser.y = 0;
    p.normal = glm::normalize(toUser);
    p.up = Vec3(0, 1, 0);
    p.right = glm::normalize(glm::cross(p.up, p.normal));
    return p;
}

Vec3 panelPoint(const PanelPlacement& panel, const glm::dvec2& pixel) {
    const double u = pixel.x / kPanelPixelsWide - 0.5, v = 0.5 - pixel.y / kPanelPixelsHigh;
    return panel.centre + u * panel.width * panel.right + v * panel.height * panel.up;
}

std::optional<glm::dvec2> rayHitPanel(const PanelPlacement& panel, const Vec3& origin, const Vec3& direction) {
    const double length = glm::length(direction);
    if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
    const Vec3 d = direction / length;
    // Toward the face: the ray must run against the normal, by more than a grazing angle.
    const double along = glm::dot(d, panel.normal);
    if (along > -1e-3) return std::nullopt;
    const double t = glm::dot(panel.centre - origin, panel.normal) / along;
    if (t < 0) return std::nullopt;  // the plane is behind the origin
    const Vec3 hit = origin + t * d - panel.centre;
    const double u = glm::dot(hit, panel.right) / panel.width, v = glm::dot(hit, panel.up) / panel.height;
    if (std::abs(u) > 0.5 || std::abs(v) > 0.5) return std::nullopt;
    return glm::dvec2((u + 0.5) * kPanelPixelsWide, (0.5 - v) * kPanelPixelsHigh);
}

namespace {

constexpr double kMargin = 12, kAnswerPitch = 88, kAnswerWidth = 80, kAnswerHeight = 30, kAnswerBelowText = 20;

void checkItem(int item) {
    if (item < 0 || item >= kPanelQuestionCount)
        throw std::out_of_range("questionnaire item " + std::to_string(item) + " is not 0.." +
                                std::to_string(kPanelQuestionCount - 1));
}

}  // namespace

PanelRect questionnaireItemText(int item) {
    checkItem(item);
    return {kMargin, kQuestionnaireHeaderPixels + item * kQuestionnaireRowPixels, kPanelPixelsWide - 2 * kMargin,
            kAnswerBelowText};
}

PanelRect questionnaireAnswer(int item, int value) {
    checkItem(item);
    if (value < 1 || value > 7) throw std::out_of_range("questionnaire answer " + std::to_string(value) + " is not 1..7");
    return {kMargin + (value - 1) * kAnswerPitch, kQuestionnaireHeaderPixels + item * kQuestionnaireRowPixels + kAnswerBelowText,
            kAnswerWidth, kAnswerHeight};
}

PanelRect questionnaireDone() {
    const double top = kQuestionnaireHeaderPixels + kPanelQuestionCount * kQuestionnaireRowPixels + 8;
    return {kPanelPixelsWide / 2.0 - 90, top, 180, 40};
}

PanelRect chooserEntry(int entry) {
    if (entry < 0 || entry >= kChooserEntryCount)
        throw std::out_of_range("chooser entry " + std::to_string(entry) + " is not 0.." +
                                std::to_string(kChooserEntryCount - 1));
    constexpr double kGap = 16, kRowPitch = 70, kHeight = 58;
    const double width = (kPanelPixelsWide - 2 * kMargin - kGap) / 2;
    const int column = entry / 5, row = entry % 5;
    return {kMargin + column * (width + kGap), kChooserHeaderPixels + row * kRowPitch, width, kHeight};
}

PanelRect walkinTopView() {
    constexpr double kSide = 340;
    return {(kPanelPixelsWide - kSide) / 2, kPanelPixelsHigh - kSide - 16, kSide, kSide};
}

glm::dvec2 walkinTopViewPixel(const Vec3& centre, const Vec3& forward, const Vec3& p) {
    Vec3 f(forward.x, 0, forward.z);
    f = glm::length(f) < 1e-9 ? Vec3(0, 0, -1) : glm::normalize(f);
    const Vec3 right(-f.z, 0, f.x);  // the horizontal right of a user facing f (y up)
    const Vec3 d = p - centre;
    const PanelRect area = walkinTopView();
    const double perMetre = area.width / kWalkinTopViewMetres;
    return area.centre() + glm::dvec2(glm::dot(d, right), -glm::dot(d, f)) * perMetre;
}

Pose gripAimingAt(const Vec3& grip, const Vec3& target, const Pose& aimInGrip) {
    // The aim's -Z in the grip's frame; the rotation must carry it onto the direction from the
    // aim's origin to the target. The origin moves with the rotation (the offset is a few cm),
    // so a few rounds settle it to well under a micrometre at arm's length.
    const Vec3 aimForward = aimInGrip.rotation * Vec3(0, 0, -1);
    Pose pose{grip, Quat(1, 0, 0, 0)};
    for (int round = 0; round < 8; ++round) {
        const Vec3 origin = transformPoint(pose, aimInGrip.position);
        pose.rotation = shortestArc(aimForward, target - origin);
    }
    return pose;
}

}  // namespace fa
