#pragma once
// The study flow for one participant (seed paper §4.2.2, issue 7): the four conditions (SA and
// DA, each uniform and fitted) in the participant's row of the balanced Latin square, DA made
// for them by make-avatar's code, the embodiment exercises in each, then the questionnaire,
// every answer saved to the study's one long-form CSV as it is given. Headless, the
// participant is the simulated user and its answers come from a model of what it felt
// (simulatedAnswers): the data flow is real, the answers are not data.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "avatar.h"
#include "profile.h"
#include "questionnaire.h"
#include "simulated_body.h"
#include "skeleton_fit.h"
#include "study_design.h"

namespace fa {

// What the simulated participant noticed in one condition.
struct SimulatedImpression {
    double handErrorMetres = 0;     // mean controller-to-avatar-wrist distance, arms exercise
    double proportionMismatch = 0;  // how far the avatar's chains (arms, legs, shoulders, spine,
                                    // neck) are from the participant's, summed, over their sum
};

// A model, documented in app/README.md ("The study flow"): the body feels changed with the proportions' mismatch;
// ownership falls with the mismatch and with hands that miss the controllers; agency with the
// latter. Each answer takes a participant's own -1/0/+1 (seeded), clamped to 1..7.
Answers simulatedAnswers(const SimulatedImpression& impression, std::uint64_t seed);

struct StudyParticipant {
    std::string id;                // the CSV's participant column (no commas, no line breaks)
    int index = 0;                 // 0-based order of arrival: the Latin square's row
    BodyGender gender = BodyGender::Male;
    Profile profile;               // from their calibration; needs the walk-in
    SimulatedBody body;            // the simulated user who plays them
};

struct StudyConditionResult {
    int order = 0;                 // 1-based
    StudyCondition condition;
    std::string avatar;            // "SA_female", "DA_wide_long_female"
    SimulatedImpression impression;
    EmbodimentScores scores;
};

// The participant's two avatars: SA of their gender, and DA made for them from their profile
// (as make-avatar makes it), written as `dir/<id>_<DA name>.glb`.
struct StudyAvatars {
    std::string saName, daName;
    Avatar sa, da;
    const Avatar& of(StudyAvatar a) const { return a == StudyAvatar::SA ? sa : da; }
    const std::string& nameOf(StudyAvatar a) const { return a == StudyAvatar::SA ? saName : daName; }
};
StudyAvatars makeStudyAvatars(const StudyParticipant& participant, const std::filesystem::path& dir);

// How far `avatar` shown with `method` is from the participant (SimulatedImpression's).
double proportionMismatch(const Skeleton& avatar, const Profile& participant, ScalingMethod method);
// The seed of the participant's own turn in a condition's modelled answers.
std::uint64_t conditionAnswerSeed(const std::string& participant, const StudyCondition& condition);

// Throws InputError naming the field when the profile has no walk-in (every condition's
// offsets come from it).
void requireWalkin(const Profile& profile);

// Runs the four conditions, writing each answer into `csv` (recordResponse: atomically, the
// same participant and condition replacing the earlier row) and DA's avatar as
// `dir/<id>_<DA name>.glb`. Prints each condition. Throws InputError when the profile has no
// walk-in (the offsets for each avatar come from it), naming the field.
std::vector<StudyConditionResult> runStudySession(const StudyParticipant& participant,
                                                  const std::filesystem::path& csv, const std::filesystem::path& dir);

// The participants already in a study CSV other than `id`: the next one's index. 0 when there
// is no file.
int participantsBefore(const std::filesystem::path& csv, const std::string& id);

}  // namespace fa
