#pragma once
// One calibration shared by a test process's exercises tests: the guided session with the
// simulated user (seed 1), and the avatar the exercises fit.
#include "avatar_source.h"
#include "guided_session.h"

namespace fa::testing_support {

struct CalibratedUser {
    GuidedSessionOptions options;
    GuidedSessionResult result;
    Avatar avatar = resolveAvatar("SA_male");
    CalibratedUser() { result = runGuidedSession(options, {}); }
};

inline const CalibratedUser& calibratedUser() {
    static const CalibratedUser c;
    return c;
}

}  // namespace fa::testing_support
