#include "study_design.h"

#include <cmath>
#include <stdexcept>

namespace fa {

std::string StudyCondition::name() const {
    return std::string(avatar == StudyAvatar::SA ? "SA" : "DA") + "_" + scalingMethodName(method);
}

const std::vector<StudyCondition>& studyConditions() {
    static const std::vector<StudyCondition> conditions{{StudyAvatar::SA, ScalingMethod::Uniform},
                                                        {StudyAvatar::SA, ScalingMethod::Fitted},
                                                        {StudyAvatar::DA, ScalingMethod::Uniform},
                                                        {StudyAvatar::DA, ScalingMethod::Fitted}};
    return conditions;
}

std::vector<std::vector<int>> balancedLatinSquare(int n) {
    if (n < 1) throw std::invalid_argument("balancedLatinSquare: needs at least one condition");
    // First row 0, 1, n-1, 2, n-2, ...; row r adds r to every entry (mod n).
    std::vector<int> first;
    for (int k = 0, low = 1, high = n - 1; k < n; ++k) {
        if (k == 0) first.push_back(0);
        else if (k % 2 == 1) first.push_back(low++);
        else first.push_back(high--);
    }
    std::vector<std::vector<int>> rows;
    for (int r = 0; r < n; ++r) {
        std::vector<int> row;
        for (int c : first) row.push_back((c + r) % n);
        rows.push_back(row);
    }
    if (n % 2 == 1)  // odd n: carry-over balances only with every row also reversed
        for (int r = 0; r < n; ++r) rows.emplace_back(rows[r].rbegin(), rows[r].rend());
    return rows;
}

std::vector<StudyCondition> conditionOrder(int participantIndex) {
    if (participantIndex < 0) throw std::invalid_argument("conditionOrder: negative participant index");
    static const std::vector<std::vector<int>> square = balancedLatinSquare(int(studyConditions().size()));
    std::vector<StudyCondition> order;
    for (int c : square[size_t(participantIndex) % square.size()]) order.push_back(studyConditions()[size_t(c)]);
    return order;
}

DifferentAvatar differentAvatar(const Profile& participant, BodyGender gender) {
    const char* suffix = gender == BodyGender::Male ? "_male" : "_female";
    const AvatarProportions sa = *presetProportions(std::string("SA") + suffix);
    const AvatarProportions narrow = *presetProportions(std::string("N_SA") + suffix);
    const AvatarProportions wide = *presetProportions(std::string("W_SA") + suffix);
    const AvatarProportions longLegs = *presetProportions(std::string("L_LA") + suffix);
    const AvatarProportions shortLegs = *presetProportions(std::string("S_LA") + suffix);

    const Measurements& m = participant.measurements;
    double hipHeight = m.legLength;
    if (participant.joints.leftHip && participant.joints.rightHip)
        hipHeight = 0.5 * (participant.joints.leftHip->y + participant.joints.rightHip->y);
    // Proportions over eye height, which uniform scaling matches (§3.3.1), so what is left is
    // what the user would see differ.
    const double shoulders = m.shoulderWidth / m.eyeHeight, legs = hipHeight / m.eyeHeight;
    auto ratio = [](const AvatarProportions& p, double AvatarProportions::*length) { return p.*length / p.eyeHeight; };

    DifferentAvatar da;
    da.proportions = sa;
    da.wideShoulders = std::abs(ratio(wide, &AvatarProportions::shoulderWidth) - shoulders) >
                       std::abs(ratio(narrow, &AvatarProportions::shoulderWidth) - shoulders);
    da.longLegs = std::abs(ratio(longLegs, &AvatarProportions::legLength) - legs) >
                  std::abs(ratio(shortLegs, &AvatarProportions::legLength) - legs);
    da.proportions.shoulderWidth = (da.wideShoulders ? wide : narrow).shoulderWidth;
    da.proportions.legLength = (da.longLegs ? longLegs : shortLegs).legLength;
    da.name = std::string("DA_") + (da.wideShoulders ? "wide" : "narrow") + "_" + (da.longLegs ? "long" : "short") + suffix;
    return da;
}

}  // namespace fa
