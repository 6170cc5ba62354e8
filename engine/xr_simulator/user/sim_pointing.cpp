#include "sim_pointing.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "error.h"
#include "panel_layout.h"
#include "text.h"

namespace fa::xrsim {
namespace {

static_assert(kSimAnswerCount == kPanelQuestionCount);

// A person's pace, quickened: the hand travels to the next button, rests on it, pulls the
// trigger, lets go. Seconds.
constexpr double kButtonReachSeconds = 0.3, kSettleSeconds = 0.1, kPressSeconds = 0.12, kReleaseSeconds = 0.08;
// After "done": standing still while the session shows the scores and ends.
constexpr double kAfterDoneSeconds = 2.0;

bool pressedAt(const Playback& p, size_t f, int role) {
    const auto& now = p.frames[f][role];
    const auto& before = p.frames[f - 1][role];
    return now && before && now->trigger && !before->trigger;
}

}  // namespace

Vec3 pointingHandBefore(const Pose& hmd) {
    Vec3 forward = forwardOf(hmd);
    forward.y = 0;
    forward = glm::length(forward) < 1e-6 ? Vec3(0, 0, -1) : glm::normalize(forward);
    const Vec3 hmdRight(-forward.z, 0, forward.x);
    return hmd.position + 0.15 * hmdRight + 0.3 * forward - Vec3(0, 0.4, 0);
}

std::optional<SimAnswers> simAnswers(const std::string& written, bool builtInUser) {
    if (written.empty()) return builtInUser ? std::optional<SimAnswers>(kDefaultSimAnswers) : std::nullopt;
    const std::string& text = written;
    if (text == "none") return std::nullopt;
    SimAnswers answers{};
    std::istringstream in(text);
    std::string item;
    int n = 0;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const long a = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end || a < 1 || a > 7)
            throw InputError("FITTED_AVATARS_SIM_ANSWERS: item " + std::to_string(n + 1) + " '" + item +
                             "' is not an answer 1..7");
        if (n == kSimAnswerCount)
            throw InputError("FITTED_AVATARS_SIM_ANSWERS: more than " + std::to_string(kSimAnswerCount) + " answers");
        answers[n++] = int(a);
    }
    if (n != kSimAnswerCount)
        throw InputError("FITTED_AVATARS_SIM_ANSWERS: " + std::to_string(n) + " answers, the questionnaire has " +
                         std::to_string(kSimAnswerCount) + " (or 'none')");
    return answers;
}

std::string appendPointingUser(Playback& p, const SimAnswers& answers, bool calibrationSkipped, size_t* out_doneClick) {
    constexpr int right = int(UserPath::RightHand), head = int(UserPath::Head);
    int presses = 0;
    std::optional<Pose> facing;
    if (calibrationSkipped && !p.frames.empty() && p.frames.front()[head]) {
        facing = p.frames.front()[head]->pose;
        presses = 2;  // the calibration's, before the playback
    }
    for (size_t f = 1; f < p.frames.size() && !calibrationSkipped; ++f)
        for (int role : {int(UserPath::LeftHand), right})
            if (pressedAt(p, f, role)) {
                // The second press is step 4's, where the session places the mirror and the
                // panel; later ones (grabbing balls in the exercises) face anywhere.
                if (++presses == 2 && p.frames[f][head]) facing = p.frames[f][head]->pose;
                break;  // both at one sample are one press (session-flow.md)
            }
    if (presses < 2 || !facing)
        return "no questionnaire pointing: the recording has " + std::to_string(presses) +
               " trigger presses, not the calibration's two";
    const std::optional<PointingAppended> added = appendPointingFrom(p, answers, *facing);
    if (!added) return "no questionnaire pointing: the HMD or the right controller was never seen";
    if (out_doneClick) *out_doneClick = added->doneClick;
    std::string list;
    for (int a : answers) {
        if (!list.empty()) list += ',';
        list += std::to_string(a);
    }
    return formatText("at the end of the playback the simulated user answers the questionnaire by pointing (%s), the "
                      "panel placed for the HMD at %s: %zu frames",
                      list.c_str(), calibrationSkipped ? "the first frame" : "the walk-in press", added->frames);
}

std::optional<PointingAppended> appendPointingFrom(Playback& p, const SimAnswers& answers, const Pose& facing) {
    constexpr int right = int(UserPath::RightHand), head = int(UserPath::Head);
    // Every device holds its last pose; the right hand does the pointing.
    std::array<std::optional<SimSample>, kUserPathCount> last;
    for (const auto& frame : p.frames)
        for (int role = 0; role < kUserPathCount; ++role)
            if (frame[role]) last[role] = frame[role];
    if (!last[head] || !last[right]) return std::nullopt;
    for (auto& s : last)
        if (s) s->trigger = false;
    const PanelPlacement panel = panelBesideMirror(facing);
    // In front of the chest, a little right: where a hand rests to point.
    const Pose hmd = last[head]->pose;
    const Vec3 hand = pointingHandBefore(hmd);

    std::int64_t t = p.frameOffsetNs.empty() ? 0 : p.frameOffsetNs.back();
    Pose from = last[right]->pose;
    auto emit = [&](const Pose& rightPose, bool trigger, double seconds) {
        const int n = std::max(1, int(seconds * 1e9 / kFrameNs + 0.5));
        for (int i = 0; i < n; ++i) {
            auto frame = last;
            frame[right] = SimSample{rightPose, trigger};
            p.frames.push_back(frame);
            t += kFrameNs;
            p.frameOffsetNs.push_back(t);
        }
    };
    // Returns the frame the trigger is let go in: where ImGui clicks the button.
    auto pointAt = [&](const glm::dvec2& pixel) {
        const Pose aimed = gripAimingAt(hand, panelPoint(panel, pixel), kSimAimInGrip);
        // The reach: eased from where the hand was, a frame at a time.
        const int n = std::max(1, int(kButtonReachSeconds * 1e9 / kFrameNs + 0.5));
        for (int i = 1; i <= n; ++i) {
            const double s = double(i) / n, e = s * s * (3 - 2 * s);
            emit({glm::mix(from.position, aimed.position, e), glm::slerp(from.rotation, aimed.rotation, e)}, false,
                 1.0 / 90);
        }
        emit(aimed, false, kSettleSeconds);
        emit(aimed, true, kPressSeconds);
        const size_t letGo = p.frames.size();
        emit(aimed, false, kReleaseSeconds);
        from = aimed;
        return letGo;
    };
    const size_t before = p.frames.size();
    for (int item = 0; item < kSimAnswerCount; ++item) pointAt(questionnaireAnswer(item, answers[item]).centre());
    const size_t doneClick = pointAt(questionnaireDone().centre());
    emit(from, false, kAfterDoneSeconds);
    return PointingAppended{p.frames.size() - before, doneClick};
}

}  // namespace fa::xrsim
