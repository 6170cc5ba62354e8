#pragma once
// One way to check an XrResult (STYLE.md, after hello_xr): at the call, with the call's name,
// "XrResult failure [XR_ERROR_RUNTIME_UNAVAILABLE] Origin: xrCreateInstance".
#include <openxr/openxr.h>

#include <stdexcept>
#include <string>

namespace fa::xr {

class XrFailure : public std::runtime_error {
public:
    XrFailure(XrResult result, const std::string& what) : std::runtime_error(what), result_(result) {}
    XrResult result() const { return result_; }

private:
    XrResult result_;
};

// "XR_ERROR_RUNTIME_UNAVAILABLE"; works without an instance (there may be none to ask).
std::string resultName(XrResult result);

// Returns the result when it is a success code (XR_SESSION_LOSS_PENDING, XR_EVENT_UNAVAILABLE
// and the like are successes the caller may look at); throws XrFailure otherwise.
XrResult check(XrResult result, const char* origin);

}  // namespace fa::xr
