#include "sim_environment.h"

#include <cstdlib>

namespace fa::xrsim {
namespace {

std::string variable(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

}  // namespace

SimEnvironment readSimEnvironment() {
    SimEnvironment e;
    e.view = variable("FITTED_AVATARS_SIM_VIEW");
    e.frames = variable("FITTED_AVATARS_SIM_FRAMES");
    e.framesEvery = variable("FITTED_AVATARS_SIM_FRAMES_EVERY");
    e.renderEvery = variable("FITTED_AVATARS_SIM_RENDER_EVERY");
    e.pace = variable("FITTED_AVATARS_SIM_PACE");
    e.spaces = variable("FITTED_AVATARS_SIM_SPACES");
    e.formats = variable("FITTED_AVATARS_SIM_FORMATS");
    e.controller = variable("FITTED_AVATARS_SIM_CONTROLLER");
    e.trackers = variable("FITTED_AVATARS_SIM_TRACKERS");
    e.depth = variable("FITTED_AVATARS_SIM_DEPTH");
    e.recording = variable("FITTED_AVATARS_SIM_RECORDING");
    e.seed = variable("FITTED_AVATARS_SIM_SEED");
    e.start = variable("FITTED_AVATARS_SIM_START");
    e.roles = variable("FITTED_AVATARS_SIM_ROLES");
    e.swap = variable("FITTED_AVATARS_SIM_SWAP");
    e.choose = variable("FITTED_AVATARS_SIM_CHOOSE");
    e.conditions = variable("FITTED_AVATARS_SIM_CONDITIONS");
    e.exercises = variable("FITTED_AVATARS_SIM_EXERCISES");
    e.answers = variable("FITTED_AVATARS_SIM_ANSWERS");
    e.exerciseSeed = variable("FITTED_AVATARS_EXERCISE_SEED");
    e.dropout = variable("FITTED_AVATARS_SIM_DROPOUT");
    e.reserial = variable("FITTED_AVATARS_SIM_RESERIAL");
    e.garbage = variable("FITTED_AVATARS_SIM_GARBAGE");
    return e;
}

}  // namespace fa::xrsim
