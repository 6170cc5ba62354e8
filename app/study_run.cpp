#include "study_run.h"

#include <stdexcept>
#include <utility>

namespace fa {

StudyRun::StudyRun(const StudyParticipant& who, std::filesystem::path csv, std::filesystem::path dir)
    : who_(who), csv_(std::move(csv)), dir_(std::move(dir)), order_(conditionOrder(who.index)) {}

const StudyAvatars& StudyRun::makeAvatars() { return avatars_.emplace(makeStudyAvatars(who_, dir_)); }

const StudyAvatars& StudyRun::avatars() const {
    if (!avatars_) throw std::logic_error("StudyRun: the avatars are not made yet");
    return *avatars_;
}

void StudyRun::requireStage(StudyStage expected, const char* what) const {
    if (stage_ != expected) throw std::logic_error(std::string("StudyRun: ") + what + " out of turn");
}

bool StudyRun::beginNext() {
    if (stage_ != StudyStage::NotBegun) requireStage(StudyStage::Answered, "a condition begun");
    avatars();  // each condition shows one of them
    if (current_ + 1 == conditions()) return false;
    ++current_;
    stage_ = StudyStage::Exercises;
    return true;
}

const StudyCondition& StudyRun::condition() const {
    if (current_ < 0) throw std::logic_error("StudyRun: no condition has begun");
    return order_[current_];
}

const Avatar& StudyRun::avatar() const { return avatars().of(condition().avatar); }
const std::string& StudyRun::avatarName() const { return avatars().nameOf(condition().avatar); }

void StudyRun::exercisesOver() {
    if (stage_ == StudyStage::NotBegun) throw std::logic_error("StudyRun: exercises over before a condition began");
    if (stage_ == StudyStage::Exercises) stage_ = StudyStage::Questionnaire;
}

QuestionnaireResponse StudyRun::row(const Answers& answers) const {
    return {who_.id, placeInOrder(), condition().name(), avatarName(), answers};
}

void StudyRun::record(const Answers& answers) {
    requireStage(StudyStage::Questionnaire, "an answer recorded");
    recordResponse(csv_.string(), row(answers));  // throws before anything is counted
    submitted(true);
}

void StudyRun::submitted(bool saved) {
    requireStage(StudyStage::Questionnaire, "a questionnaire submitted");
    stage_ = StudyStage::Answered;
    ++answered_;
    if (saved) ++saved_;
}

SimulatedImpression StudyRun::impression(double handErrorMetres) const {
    return {handErrorMetres, proportionMismatch(avatar().skeleton, who_.profile, condition().method)};
}

Answers StudyRun::modelledAnswers(const SimulatedImpression& impression) const {
    return simulatedAnswers(impression, conditionAnswerSeed(who_.id, condition()));
}

}  // namespace fa
