#pragma once
// `--set shoulders|neck|hips.FIELD=VALUE`: a capture parameter of the fitted rule overridden
// from the command line, for the accuracy commands' tuning runs.
#include <cstdlib>
#include <string>

#include "calibration_flow.h"

namespace fa::bench {

inline bool setCaptureParam(CalibrationOptions& o, const std::string& assignment) {
    const size_t dot = assignment.find('.'), eq = assignment.find('=');
    if (dot == std::string::npos || eq == std::string::npos || eq < dot) return false;
    const std::string which = assignment.substr(0, dot), field = assignment.substr(dot + 1, eq - dot - 1);
    const double v = std::atof(assignment.c_str() + eq + 1);
    CaptureParams* p = which == "shoulders" ? &o.shoulders : which == "neck" ? &o.neck : which == "hips" ? &o.hips : nullptr;
    if (!p) return false;
    if (field == "fittedMinPoints") p->fittedMinPoints = static_cast<int>(v);
    else if (field == "minCapDeg") p->minCapDeg = v;
    else if (field == "maxCentreStdError") p->maxCentreStdError = v;
    else if (field == "stableOver") p->stableOver = static_cast<int>(v);
    else if (field == "stableWithin") p->stableWithin = v;
    else if (field == "d") p->d = v;
    else if (field == "fittedD") p->fittedD = v;
    else if (field == "minTurns") p->minTurns = v;
    else if (field == "maxRms") p->maxRms = v;
    else if (field == "minSweepDeg") p->minSweepDeg = v;
    else if (field == "fittedMinSweepDeg") p->fittedMinSweepDeg = v;
    else if (field == "unfinishedMaxUncertainty") p->unfinishedMaxUncertainty = v;
    else if (field == "outliers.k") p->outliers.k = v;
    else if (field == "outliers.floor") p->outliers.floor = v;
    else return false;
    return true;
}

}  // namespace fa::bench
