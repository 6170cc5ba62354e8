#include "study_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "accuracy_evaluation.h"
#include "atomic_file.h"
#include "avatar_source.h"
#include "error.h"
#include "glb_writer.h"
#include "procedural_avatar.h"
#include "role_samples.h"
#include "session_with_profile.h"
#include "skeleton_fit.h"
#include "study_run.h"

namespace fa {
namespace {

double meanOf(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// How far the avatar shown is from the participant. `fitted` is the fitted rule's result, whose
// report gives each chain both ways: `fitted` the participant's, `original` the avatar's own
// scaled by eye height, which is what the uniform rule shows.
double mismatchOf(const FittedSkeleton& fitted, ScalingMethod method) {
    // Weighted by length, so the short neck's large relative changes do not swamp the limbs.
    double off = 0, total = 0;
    for (const ChainReport& c : fitted.chains) {
        const double shown = method == ScalingMethod::Uniform ? c.original : c.fitted;
        off += std::abs(shown - c.fitted);
        total += c.fitted;
    }
    return total > 0 ? off / total : 0.0;
}

std::uint64_t participantSeed(const std::string& id, int condition) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
    return h ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(condition + 1));
}

}  // namespace

double proportionMismatch(const Skeleton& avatar, const Profile& participant, ScalingMethod method) {
    return mismatchOf(fitSkeleton(avatar, participant, ScalingMethod::Fitted), method);
}

std::uint64_t conditionAnswerSeed(const std::string& participant, const StudyCondition& c) {
    return participantSeed(participant, static_cast<int>(c.avatar == StudyAvatar::DA) * 2 + (c.method == ScalingMethod::Fitted));
}

void requireWalkin(const Profile& profile) {
    if (!profile.walkin)
        throw InputError("profile: walkin: missing; every condition's offsets come from the walk-in (fitted-avatars "
                         "session --profile FILE --redo 4 takes it)");
}

StudyAvatars makeStudyAvatars(const StudyParticipant& who, const std::filesystem::path& dir) {
    StudyAvatars a;
    a.saName = std::string("SA_") + (who.gender == BodyGender::Male ? "male" : "female");
    a.sa = resolveAvatar(a.saName);
    const DifferentAvatar da = differentAvatar(who.profile, who.gender);
    a.daName = da.name;
    a.da = makeProceduralAvatar(da.proportions, da.name);  // as make-avatar makes it
    writeFileAtomically(dir / (who.id + "_" + da.name + ".glb"), formatGlb(a.da));
    return a;
}

Answers simulatedAnswers(const SimulatedImpression& im, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto answer = [&](double level) {
        const int jitter = static_cast<int>(rng() % 5) - 2;  // -2..2, mostly within one step
        const int own = jitter < -1 ? -1 : jitter > 1 ? 1 : 0;
        return std::clamp(static_cast<int>(std::lround(level)) + own, 1, 7);
    };
    const double m = im.proportionMismatch, e = im.handErrorMetres;
    Answers a{};
    // embodimentQuestions()'s order: CH1..CH5, OW1..OW3, AG1..AG3.
    for (int i = 0; i < 5; ++i) a[i] = answer(1.5 + 35.0 * m);
    for (int i = 5; i < 8; ++i) a[i] = answer(6.2 - 20.0 * m - 60.0 * e);
    for (int i = 8; i < 11; ++i) a[i] = answer(6.4 - 80.0 * e);
    return a;
}

int participantsBefore(const std::filesystem::path& csv, const std::string& id) {
    std::ifstream in(csv);
    if (!in) return 0;
    std::string line;
    std::getline(in, line);  // the header; recordResponse checks it when it writes
    std::set<std::string> others;
    while (std::getline(in, line)) {
        const std::string who = line.substr(0, line.find(','));
        if (!who.empty() && who != id) others.insert(who);
    }
    return static_cast<int>(others.size());
}

std::vector<StudyConditionResult> runStudySession(const StudyParticipant& who, const std::filesystem::path& csv,
                                                  const std::filesystem::path& dir) {
    requireWalkin(who.profile);
    StudyRun study(who, csv, dir);
    study.makeAvatars();

    const SimulatedExercises simulated = simulateExercises(who.profile, who.body);
    const RecordedExercise arms{samplesByRole(simulated.arms, who.profile, "the profile", "the arms exercise"),
                                simulated.arms.wristOffset, nullptr};
    const RecordedExercise legs{samplesByRole(simulated.legs, who.profile, "the profile", "the legs exercise"),
                                simulated.legs.wristOffset, nullptr};

    std::vector<StudyConditionResult> results;
    while (study.beginNext()) {
        const StudyCondition& c = study.condition();
        // The exercises with this avatar and method, then the questionnaire.
        const EvaluationCondition run =
            evaluateCondition(who.profile, study.avatar().skeleton, study.avatarName(), c.method, arms, legs);
        study.exercisesOver();
        StudyConditionResult r;
        r.order = study.placeInOrder();
        r.condition = c;
        r.avatar = study.avatarName();
        r.impression = study.impression(0.5 * (meanOf(run.arms.handDist[0]) + meanOf(run.arms.handDist[1])));
        const Answers answers = study.modelledAnswers(r.impression);
        r.scores = scoreEmbodiment(answers);
        study.record(answers);
        std::printf("  %d. %-10s %-22s hands %.1f cm off, proportions %.1f %% off: change %.1f, ownership %.1f, "
                    "agency %.1f, SoE %.2f\n",
                    r.order, c.name().c_str(), r.avatar.c_str(), r.impression.handErrorMetres * 100,
                    r.impression.proportionMismatch * 100, r.scores.change, r.scores.ownership, r.scores.agency,
                    r.scores.soe);
        results.push_back(r);
    }
    return results;
}

}  // namespace fa
