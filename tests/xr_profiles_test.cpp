// Every interaction profile of the OpenXR 1.0 core specification, with every binding path it
// defines, suggested to the simulator runtime through the loader and the core validation layer
// (issue 20: the spec has a runtime accept bindings for every profile it defines, present or
// not). The list is the Khronos registry's (tests/fixtures/openxr_interaction_profiles.txt),
// not the runtime's own table. Also the bound sources' names, and a runtime whose controllers
// have only one profile.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"
#include "xr_runtime_fixture.h"

namespace fa {
namespace {

struct Component {
    std::string subpath, type, onlyOn;
};
struct Profile {
    std::string path;
    std::vector<std::string> users;
    std::vector<Component> components;
};

std::vector<Profile> registryProfiles() {
    std::ifstream in(std::string(FA_SOURCE_DIR) + "/tests/fixtures/openxr_interaction_profiles.txt");
    std::vector<Profile> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string first;
        words >> first;
        if (first == "profile") out.push_back({});
        if (first == "profile") words >> out.back().path;
        else if (first == "user") out.back().users.emplace_back(), words >> out.back().users.back();
        else {
            Component c{first, "", ""};
            words >> c.type >> c.onlyOn;
            out.back().components.push_back(c);
        }
    }
    return out;
}

XrActionType actionType(const std::string& type) {
    if (type == "boolean") return XR_ACTION_TYPE_BOOLEAN_INPUT;
    if (type == "float") return XR_ACTION_TYPE_FLOAT_INPUT;
    if (type == "vector2f") return XR_ACTION_TYPE_VECTOR2F_INPUT;
    if (type == "pose") return XR_ACTION_TYPE_POSE_INPUT;
    return XR_ACTION_TYPE_VIBRATION_OUTPUT;
}

class XrProfiles : public XrRuntime {
protected:
    // One action of each type, with no subaction paths, so that any top-level path may bind it.
    void makeActions() {
        XrActionSetCreateInfo setInfo{XR_TYPE_ACTION_SET_CREATE_INFO};
        std::strcpy(setInfo.actionSetName, "profiles");
        std::strcpy(setInfo.localizedActionSetName, "Profiles");
        XR_OK(xrCreateActionSet(instance, &setInfo, &set));
        for (const char* type : {"boolean", "float", "vector2f", "pose", "vibration"}) {
            XrActionCreateInfo info{XR_TYPE_ACTION_CREATE_INFO};
            std::strcpy(info.actionName, type);
            std::strcpy(info.localizedActionName, type);
            info.actionType = actionType(type);
            XR_OK(xrCreateAction(set, &info, &actions[type]));
        }
    }
    XrResult suggest(const std::string& profile, const std::vector<std::pair<std::string, std::string>>& bindings) {
        std::vector<XrActionSuggestedBinding> list;
        for (const auto& [type, path] : bindings) list.push_back({actions[type], toPath(path.c_str())});
        XrInteractionProfileSuggestedBinding s{XR_TYPE_INTERACTION_PROFILE_SUGGESTED_BINDING};
        s.interactionProfile = toPath(profile.c_str());
        s.countSuggestedBindings = static_cast<uint32_t>(list.size());
        s.suggestedBindings = list.data();
        return xrSuggestInteractionProfileBindings(instance, &s);
    }
    XrActionSet set = XR_NULL_HANDLE;
    std::map<std::string, XrAction> actions;
};

TEST_F(XrProfiles, EveryCoreProfileIsAcceptedWithEveryBindingPathItDefines) {
    createInstance();
    makeActions();
    const std::vector<Profile> profiles = registryProfiles();
    ASSERT_EQ(profiles.size(), 10u) << "nine core profiles and the VIVE tracker's";
    int paths = 0;
    for (const Profile& p : profiles) {
        std::vector<std::pair<std::string, std::string>> bindings;
        for (const std::string& user : p.users)
            for (const Component& c : p.components)
                if (c.onlyOn.empty() || c.onlyOn == user) bindings.emplace_back(c.type, user + c.subpath);
        paths += static_cast<int>(bindings.size());
        EXPECT_EQ(suggest(p.path, bindings), XR_SUCCESS) << p.path;
        // And one by one, so that a refusal names its path.
        for (const auto& b : bindings) EXPECT_EQ(suggest(p.path, {b}), XR_SUCCESS) << p.path << " " << b.second;
    }
    EXPECT_GT(paths, 300);
}

TEST_F(XrProfiles, APathAProfileDoesNotDefineIsRefused) {
    createInstance();
    makeActions();
    const std::string touch = "/interaction_profiles/oculus/touch_controller";
    EXPECT_EQ(suggest(touch, {{"boolean", "/user/hand/left/input/x/click"}}), XR_SUCCESS);
    EXPECT_EQ(suggest(touch, {{"boolean", "/user/hand/right/input/x/click"}}), XR_ERROR_PATH_UNSUPPORTED)
        << "X is on the left Touch controller only";
    EXPECT_EQ(suggest(touch, {{"boolean", "/user/hand/left/input/a/click"}}), XR_ERROR_PATH_UNSUPPORTED);
    EXPECT_EQ(suggest("/interaction_profiles/microsoft/xbox_controller", {{"boolean", "/user/hand/left/input/a/click"}}),
              XR_ERROR_PATH_UNSUPPORTED)
        << "the gamepad is /user/gamepad";
    EXPECT_EQ(suggest("/interaction_profiles/htc/vive_pro", {{"boolean", "/user/head/input/volume_up/click"}}), XR_SUCCESS);
    EXPECT_EQ(suggest("/interaction_profiles/microsoft/motion_controller", {{"vibration", "/user/hand/left/input/haptic"}}),
              XR_ERROR_PATH_UNSUPPORTED)
        << "a haptic is an output";
    EXPECT_EQ(suggest("/interaction_profiles/acme/teleporter", {{"boolean", "/user/hand/left/input/select/click"}}),
              XR_ERROR_PATH_UNSUPPORTED);
}

// The Windows Mixed Reality controller as the runtime's only kind: the application that
// suggested it among others gets it, its trigger bound, and names for what is bound.
TEST_F(XrProfiles, AOneProfileRuntimeBindsThatProfileAndNamesItsSources) {
    {
        const testing_support::ScopedEnv controller("FITTED_AVATARS_SIM_CONTROLLER",
                                                    "/interaction_profiles/microsoft/motion_controller");
        createInstance();
    }
    createSession();
    makeActions();
    const std::vector<std::pair<std::string, std::string>> vive = {{"boolean", "/user/hand/left/input/trigger/click"}};
    const std::vector<std::pair<std::string, std::string>> wmr = {{"float", "/user/hand/left/input/trigger/value"},
                                                                  {"pose", "/user/hand/left/input/grip/pose"}};
    ASSERT_EQ(suggest("/interaction_profiles/htc/vive_controller", vive), XR_SUCCESS);
    ASSERT_EQ(suggest("/interaction_profiles/microsoft/motion_controller", wmr), XR_SUCCESS);
    XrSessionActionSetsAttachInfo attach{XR_TYPE_SESSION_ACTION_SETS_ATTACH_INFO};
    attach.countActionSets = 1;
    attach.actionSets = &set;
    XR_OK(xrAttachSessionActionSets(session, &attach));
    XrInteractionProfileState current{XR_TYPE_INTERACTION_PROFILE_STATE};
    XR_OK(xrGetCurrentInteractionProfile(session, toPath("/user/hand/left"), &current));
    EXPECT_EQ(current.interactionProfile, toPath("/interaction_profiles/microsoft/motion_controller"));

    XrBoundSourcesForActionEnumerateInfo which{XR_TYPE_BOUND_SOURCES_FOR_ACTION_ENUMERATE_INFO};
    which.action = actions["float"];
    uint32_t n = 0;
    XR_OK(xrEnumerateBoundSourcesForAction(session, &which, 0, &n, nullptr));
    ASSERT_EQ(n, 1u);
    XrPath source = XR_NULL_PATH;
    XR_OK(xrEnumerateBoundSourcesForAction(session, &which, 1, &n, &source));
    EXPECT_EQ(source, toPath("/user/hand/left/input/trigger/value"));
    which.action = actions["boolean"];
    XR_OK(xrEnumerateBoundSourcesForAction(session, &which, 0, &n, nullptr));
    EXPECT_EQ(n, 0u) << "the VIVE binding is not the runtime's";

    XrInputSourceLocalizedNameGetInfo name{XR_TYPE_INPUT_SOURCE_LOCALIZED_NAME_GET_INFO};
    name.sourcePath = source;
    name.whichComponents = XR_INPUT_SOURCE_LOCALIZED_NAME_USER_PATH_BIT |
                           XR_INPUT_SOURCE_LOCALIZED_NAME_INTERACTION_PROFILE_BIT |
                           XR_INPUT_SOURCE_LOCALIZED_NAME_COMPONENT_BIT;
    XR_OK(xrGetInputSourceLocalizedName(session, &name, 0, &n, nullptr));
    std::string text(n, '\0');
    XR_OK(xrGetInputSourceLocalizedName(session, &name, n, &n, text.data()));
    EXPECT_STREQ(text.c_str(), "Left Hand Motion Controller Trigger Value");
    name.whichComponents = 0;
    EXPECT_EQ(xrGetInputSourceLocalizedName(session, &name, 0, &n, nullptr), XR_ERROR_VALIDATION_FAILURE);
    checkValidation = false;  // the last call was a deliberate valid-usage error
}

TEST_F(XrProfiles, AControllerProfileThatIsNotOneFailsInstanceCreation) {
    const testing_support::ScopedEnv controller("FITTED_AVATARS_SIM_CONTROLLER", "/interaction_profiles/htc/vive_pro");
    XrInstanceCreateInfo info{XR_TYPE_INSTANCE_CREATE_INFO};
    std::snprintf(info.applicationInfo.applicationName, sizeof info.applicationInfo.applicationName, "xr_profiles_test");
    info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);
    EXPECT_NE(xrCreateInstance(&info, &instance), XR_SUCCESS);
    instance = XR_NULL_HANDLE;
}

}  // namespace
}  // namespace fa
