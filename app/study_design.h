#pragma once
// The perceptual study of the seed paper (§4.1, §4.2.2): four conditions, the Standard Avatar
// (SA) and a Different Avatar (DA), each scaled uniformly and fitted, shown to each participant
// in the order of a row of a balanced Latin square; DA made for each participant by combining
// the shoulder width and the upper/lower body ratio that differ most from theirs.
#include <string>
#include <vector>

#include "procedural_avatar.h"
#include "profile.h"
#include "skeleton_fit.h"

namespace fa {

enum class StudyAvatar { SA, DA };

struct StudyCondition {
    StudyAvatar avatar = StudyAvatar::SA;
    ScalingMethod method = ScalingMethod::Uniform;
    std::string name() const;  // "SA_uniform", "DA_fitted", as the questionnaire CSV has them
};

// SA_uniform, SA_fitted, DA_uniform, DA_fitted: the indices the Latin square orders.
const std::vector<StudyCondition>& studyConditions();

// A balanced Latin square (Williams 1949) of n conditions: every condition once in every row
// and every position, and every condition directly followed by every other equally often, so
// order and carry-over effects balance out across participants. Its rows: n for even n, 2n
// (the square and its mirror) for odd n. Throws std::invalid_argument for n < 1.
std::vector<std::vector<int>> balancedLatinSquare(int n);

// The conditions in the order participant `index` (0-based, in order of arrival) sees them:
// row index mod 4 of the square of studyConditions().
std::vector<StudyCondition> conditionOrder(int participantIndex);

// DA (§4.1): SA's proportions of the participant's gender with the shoulder width of N_SA or
// W_SA and the leg length of L_LA or S_LA, whichever of each pair lies further from the
// participant's own proportions (shoulder width and hip joint height over eye height; the hip
// height from the leg swings' hip joints, else the paper's L_leg). `name` says the choice:
// "DA_wide_long_female".
struct DifferentAvatar {
    AvatarProportions proportions;
    std::string name;
    bool wideShoulders = false, longLegs = false;
};
DifferentAvatar differentAvatar(const Profile& participant, BodyGender gender);

}  // namespace fa
