#pragma once
// FITTED_AVATARS_SIM_DROPOUT=ROLE:START:SECONDS[,...]: devices taken out of tracking for a
// while, for tests and demonstrations. The headless simulated user (`session`) and the
// simulator runtime (engine/xr_simulator) read the same variable with this one parser.
#include <string>
#include <vector>

#include "simulation.h"

namespace fa {

// ROLE is a profile role name (head, left_hand, right_hand, root, left_foot, right_foot),
// START and SECONDS simulated seconds (START >= 0, SECONDS > 0). Empty text: no outage. Throws
// InputError naming the item that is not of that form.
// `variable` names the list in the message (FITTED_AVATARS_SIM_GARBAGE reads the same form).
std::vector<SimOutage> parseSimOutages(const std::string& text, const std::string& variable = "FITTED_AVATARS_SIM_DROPOUT");

}  // namespace fa
