#pragma once
// What `session --xr` and `study --xr` share in what they say: each progress line flushed as it
// comes, a failure as one line on stderr, what the OpenXR runtime failing them says (the
// XrResult named and, where no runtime could be loaded, how to give the loader one), and
// whether the Vulkan validation layer is asked for.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "xr_check.h"

namespace fa {

// One line on stdout, flushed: a test or a person watching sees each step as it passes.
inline void sayLine(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// "fitted-avatars VERB: LINE" on stderr; the exit status 1.
inline int failLine(const char* verb, const std::string& line) {
    std::fprintf(stderr, "fitted-avatars %s: %s\n", verb, line.c_str());
    return 1;
}

// FA_VULKAN_VALIDATION, as for the headless session's pictures: the Vulkan validation layer on
// the instance the runtime creates, and the run fails on anything it reports.
inline bool vulkanValidationRequested() {
    const char* v = std::getenv("FA_VULKAN_VALIDATION");
    return v && *v && std::string(v) != "0";
}

inline std::string xrFailureLine(const xr::XrFailure& e) {
    if (e.result() == XR_ERROR_RUNTIME_UNAVAILABLE || e.result() == XR_ERROR_RUNTIME_FAILURE)
        return std::string(e.what()) +
               " (no OpenXR runtime could be loaded: start one, or set XR_RUNTIME_JSON to a runtime's "
               "manifest, such as the simulator's fitted-avatars-simulator.json beside this program)";
    return e.what();
}

}  // namespace fa
