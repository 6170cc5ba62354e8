#pragma once
// One participant's study as every surface runs it (seed paper §4.2.2, issue 18): the four
// conditions in the participant's row of the Latin square, one after another; each with its
// avatar (SA, or DA made for them) fitted as the condition says; its exercises, then its
// questionnaire, whose answers become the condition's one row of the study CSV. A session ended
// early keeps the rows already written: each is written (atomically) as it is answered.
//
// The surfaces only draw and read: the headless study (runStudySession), the window
// (StudyWindowRun, desktop_study.cpp) and the headset (XrStudyRun, xr_study.cpp) each begin the
// conditions here, say when the exercises are over, and hand the answers back.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "questionnaire.h"
#include "study_session.h"

namespace fa {

// Where the current condition stands.
enum class StudyStage {
    NotBegun,       // before the first condition (the headset waits for the devices)
    Exercises,      // the condition's exercises are running
    Questionnaire,  // its exercises are over: the questionnaire's turn
    Answered,       // its questionnaire submitted (saved, or refused by the surface)
};

class StudyRun {
public:
    // Nothing is written yet: the avatars are made by makeAvatars, once the surface is ready
    // (the headset makes them only once a runtime fits the profile).
    StudyRun(const StudyParticipant& participant, std::filesystem::path csv, std::filesystem::path dir);

    // SA of the participant's gender and DA made for them, DA written as `dir/<id>_<DA name>.glb`.
    const StudyAvatars& makeAvatars();
    const StudyAvatars& avatars() const;

    const std::vector<StudyCondition>& order() const { return order_; }
    int conditions() const { return static_cast<int>(order_.size()); }

    // The next condition begins (its exercises start): false when all have run. Only before
    // the first or after the last one's answer (std::logic_error otherwise: a surface's bug).
    bool beginNext();
    StudyStage stage() const { return stage_; }
    // The current condition: its 0-based place in the order, -1 before the first.
    int current() const { return current_; }
    const StudyCondition& condition() const;
    int placeInOrder() const { return current_ + 1; }  // 1-based, the CSV's order column
    const Avatar& avatar() const;
    const std::string& avatarName() const;

    // The current condition's exercises are over: its questionnaire's turn. Said again, or once
    // answered, nothing changes (a surface may say it each frame).
    void exercisesOver();
    // The row its answers go into: the participant, the order, the condition and the avatar,
    // with `answers`.
    QuestionnaireResponse row(const Answers& answers = {}) const;
    // Its questionnaire answered: the row written to the CSV (recordResponse; InputError, as
    // it throws, where the file is not the study's, and then nothing is counted). Only in the
    // questionnaire's turn, once (std::logic_error otherwise).
    void record(const Answers& answers);
    // Its questionnaire answered on a surface that wrote the row itself (the headset's panel,
    // which says a refused row on the spot): `saved` says whether the row went in.
    void submitted(bool saved);

    // How far it came: questionnaires submitted, and of them saved.
    int answered() const { return answered_; }
    int saved() const { return saved_; }
    bool complete() const { return answered_ == conditions(); }

    // What the simulated participant noticed in the current condition, and its modelled
    // answers (simulatedAnswers, seeded by the participant and condition): the mismatch of the
    // avatar shown with the condition's method, and the hands' mean error the surface measured.
    SimulatedImpression impression(double handErrorMetres) const;
    Answers modelledAnswers(const SimulatedImpression& impression) const;

private:
    void requireStage(StudyStage expected, const char* what) const;

    const StudyParticipant& who_;
    const std::filesystem::path csv_, dir_;
    const std::vector<StudyCondition> order_;
    std::optional<StudyAvatars> avatars_;
    int current_ = -1;
    StudyStage stage_ = StudyStage::NotBegun;
    int answered_ = 0, saved_ = 0;
};

}  // namespace fa
