#pragma once
// What `session --xr` and `study --xr` say when the OpenXR runtime fails them: one line, the
// XrResult named, and where no runtime could be loaded, how to give the loader one.
#include <string>

#include "xr_check.h"

namespace fa {

inline std::string xrFailureLine(const xr::XrFailure& e) {
    if (e.result() == XR_ERROR_RUNTIME_UNAVAILABLE || e.result() == XR_ERROR_RUNTIME_FAILURE)
        return std::string(e.what()) +
               " (no OpenXR runtime could be loaded: start one, or set XR_RUNTIME_JSON to a runtime's "
               "manifest, such as the simulator's fitted-avatars-simulator.json beside this program)";
    return e.what();
}

}  // namespace fa
