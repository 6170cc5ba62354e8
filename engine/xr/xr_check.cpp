#include "xr_check.h"

#include <openxr/openxr_reflection.h>

namespace fa::xr {

std::string resultName(XrResult result) {
    switch (result) {
#define FA_XR_RESULT_NAME(name, value) \
    case name: return #name;
        XR_LIST_ENUM_XrResult(FA_XR_RESULT_NAME)
#undef FA_XR_RESULT_NAME
        default: return "XrResult " + std::to_string(static_cast<int>(result));
    }
}

XrResult check(XrResult result, const char* origin) {
    if (XR_SUCCEEDED(result)) return result;
    throw XrFailure(result, "XrResult failure [" + resultName(result) + "] Origin: " + origin);
}

}  // namespace fa::xr
