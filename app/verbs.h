#pragma once
// One function per verb of cli.md. Each returns the exit status; bad input throws InputError
// (status 2), anything else that escapes is status 1.
#include <string>
#include <vector>

namespace fa {

using VerbArgs = std::vector<std::string>;

int runSession(const VerbArgs& args);   // also the program with no verb
int runSimulate(const VerbArgs& args);
int runCalibrate(const VerbArgs& args);
int runAnimate(const VerbArgs& args);
int runMakeAvatar(const VerbArgs& args);
int runEvaluate(const VerbArgs& args);
int runRender(const VerbArgs& args);
int runStudy(const VerbArgs& args);
int runAdjust(const VerbArgs& args);  // not in cli.md: fine adjustment after calibration
int runExport(const VerbArgs& args);  // not in cli.md: the fitted avatar as a .glb or .vrm

}  // namespace fa
