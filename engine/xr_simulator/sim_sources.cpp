// Which physical inputs an action is bound to, and their names for people (spec §11.8):
// xrEnumerateBoundSourcesForAction and xrGetInputSourceLocalizedName. Applications use them
// to show the user which button does what (hello_xr logs them).
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

#include "sim_functions.h"

namespace fa::xrsim {
namespace {

// "trigger_left/value" -> "Trigger Left Value".
std::string words(std::string_view text) {
    std::string out;
    bool start = true;
    for (char c : text) {
        if (c == '/' || c == '_') {
            out += ' ';
            start = true;
        } else {
            out += start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
            start = false;
        }
    }
    return out;
}

// "/user/hand/left" -> "Left Hand", "/user/vive_tracker_htcx/role/waist" -> "Waist Tracker".
std::string userName(std::string_view top) {
    constexpr std::string_view hand = "/user/hand/", role = "/user/vive_tracker_htcx/role/";
    if (top.starts_with(hand)) return words(top.substr(hand.size())) + " Hand";
    if (top.starts_with(role)) return words(top.substr(role.size())) + " Tracker";
    return words(top.substr(top.rfind('/') + 1));
}

const Binding* boundSource(const Session& s, XrPath source) {
    for (const auto& [action, list] : s.bindings)
        for (const Binding& b : list)
            if (b.path == source) return &b;
    return nullptr;
}

}  // namespace

XrResult XRAPI_CALL xrEnumerateBoundSourcesForAction(XrSession handle, const XrBoundSourcesForActionEnumerateInfo* info,
                                                     uint32_t capacity, uint32_t* count, XrPath* sources) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !count || info->type != XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO)
        return XR_ERROR_VALIDATION_FAILURE;
    const Action* action = runtime().actions.find(info->action);
    if (!action) return XR_ERROR_HANDLE_INVALID;
    if (std::find(s->attachedSets.begin(), s->attachedSets.end(), action->set) == s->attachedSets.end())
        return XR_ERROR_ACTIONSET_NOT_ATTACHED;
    std::vector<XrPath> paths;
    if (const std::vector<Binding>* list = bindingsOf(*s, action))
        for (const Binding& b : *list)
            if (std::find(paths.begin(), paths.end(), b.path) == paths.end()) paths.push_back(b.path);
    *count = static_cast<uint32_t>(paths.size());
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < paths.size()) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!sources) return XR_ERROR_VALIDATION_FAILURE;
    std::copy(paths.begin(), paths.end(), sources);
    return XR_SUCCESS;
}

XrResult XRAPI_CALL xrGetInputSourceLocalizedName(XrSession handle, const XrInputSourceLocalizedNameGetInfo* info,
                                                  uint32_t capacity, uint32_t* count, char* buffer) {
    std::lock_guard guard(runtime().lock);
    Session* s = runtime().sessions.find(handle);
    if (!s) return XR_ERROR_HANDLE_INVALID;
    if (!info || !count || info->type != XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO) return XR_ERROR_VALIDATION_FAILURE;
    constexpr XrInputSourceLocalizedNameFlags known = XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                                                       XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                                                       XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
    if (info->whichComponents == 0 || (info->whichComponents & ~known)) return XR_ERROR_VALIDATION_FAILURE;
    const auto& paths = s->instance->paths;
    if (info->sourcePath == XR_NULL_PATH || info->sourcePath >= paths.size()) return XR_ERROR_PATH_INVALID;
    const Binding* bound = boundSource(*s, info->sourcePath);
    if (!bound) return XR_ERROR_PATH_UNSUPPORTED;
    const std::string_view source = paths[info->sourcePath];
    const size_t io = source.find(source.find("/output/") != std::string_view::npos ? "/output/" : "/input/");
    std::string name;
    auto add = [&](const std::string& part) { name += (name.empty() ? "" : " ") + part; };
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT) add(userName(source.substr(0, io)));
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT) {
        const std::string_view profile = paths[bound->profile];
        add(words(profile.substr(profile.rfind('/') + 1)));
    }
    if (info->whichComponents & XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT)
        add(words(source.substr(source.find('/', io + 1) + 1)));
    *count = static_cast<uint32_t>(name.size() + 1);
    if (capacity == 0) return XR_SUCCESS;
    if (capacity < name.size() + 1) return XR_ERROR_SIZE_INSUFFICIENT;
    if (!buffer) return XR_ERROR_VALIDATION_FAILURE;
    std::copy(name.begin(), name.end(), buffer);
    buffer[name.size()] = '\0';
    return XR_SUCCESS;
}

}  // namespace fa::xrsim
