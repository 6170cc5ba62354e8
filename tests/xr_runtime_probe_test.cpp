// The main job's first question (xr_runtime_probe.h): is a live OpenXR runtime with a headset
// there? Through the real Khronos loader, with the simulator runtime as the live one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scratch_dir.h"
#include "xr_runtime_probe.h"

namespace fa {
namespace {

namespace fs = std::filesystem;

// Each test sets the variables the loader reads, and restores them after; the probe is given the
// same values as the program would read them (app/app_environment.h).
class RuntimeProbe : public testing_support::ScratchDirTest {
protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        for (const char* name : kNames) {
            const char* v = std::getenv(name);
            saved_.emplace_back(name, v ? std::optional<std::string>(v) : std::nullopt);
        }
        search.configHome = path("home");
        search.configDirs = path("a") + ":" + path("b");
        unsetenv("XR_RUNTIME_JSON");
        setenv("XDG_CONFIG_HOME", search.configHome.c_str(), 1);
        setenv("XDG_CONFIG_DIRS", search.configDirs.c_str(), 1);
    }
    // XR_RUNTIME_JSON, for the probe and for the loader it asks.
    void nameRuntime(const std::string& manifest) {
        search.runtimeJson = manifest;
        setenv("XR_RUNTIME_JSON", manifest.c_str(), 1);
    }
    void TearDown() override {
        for (const auto& [name, value] : saved_)
            if (value) setenv(name, value->c_str(), 1);
            else unsetenv(name);
        ScratchDirTest::TearDown();
    }
    fs::path manifestUnder(const std::string& configDir, const std::string& name = "active_runtime.json") {
        const fs::path file = dir / configDir / "openxr" / "1" / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file) << R"({"file_format_version": "1.0.0", "runtime": {"library_path": "./no-such-runtime.so"}})";
        return file;
    }
    static bool systemHasRuntime() { return fs::exists("/etc/openxr/1/active_runtime.json"); }

    static constexpr const char* kNames[] = {"XR_RUNTIME_JSON", "XDG_CONFIG_HOME", "XDG_CONFIG_DIRS"};
    std::vector<std::pair<const char*, std::optional<std::string>>> saved_;
    xr::LoaderSearch search;
};

TEST_F(RuntimeProbe, TheManifestIsLookedForWhereTheLoaderLooks) {
    if (systemHasRuntime()) GTEST_SKIP() << "this machine has /etc/openxr/1/active_runtime.json";
    EXPECT_FALSE(xr::activeRuntimeManifest(search));
    const fs::path second = manifestUnder("b");
    EXPECT_EQ(xr::activeRuntimeManifest(search), second);
    const fs::path first = manifestUnder("a");
    EXPECT_EQ(xr::activeRuntimeManifest(search), first) << "XDG_CONFIG_DIRS in its order";
#if defined(__x86_64__)
    const fs::path ownArch = manifestUnder("a", "active_runtime.x86_64.json");
    EXPECT_EQ(xr::activeRuntimeManifest(search), ownArch) << "the architecture's own name first, as newer loaders look";
#endif
    const fs::path home = manifestUnder("home");
    EXPECT_EQ(xr::activeRuntimeManifest(search), home) << "the user's own before the system's";
    nameRuntime("/somewhere/runtime.json");
    EXPECT_EQ(xr::activeRuntimeManifest(search), fs::path("/somewhere/runtime.json")) << "XR_RUNTIME_JSON names it outright";
}

TEST_F(RuntimeProbe, NoRuntimeIsSaidWithoutAskingTheLoader) {
    if (systemHasRuntime()) GTEST_SKIP() << "this machine has /etc/openxr/1/active_runtime.json";
    const xr::RuntimeProbe p = xr::probeRuntime(search);
    EXPECT_FALSE(p.headset);
    EXPECT_TRUE(p.runtime.empty());
    EXPECT_NE(p.reason.find("no OpenXR runtime is installed"), std::string::npos) << p.reason;
}

TEST_F(RuntimeProbe, ARuntimeThatCannotStartIsNamedWithItsManifest) {
    const fs::path broken = manifestUnder("home");
    nameRuntime(broken.string());
    const xr::RuntimeProbe p = xr::probeRuntime(search);
    EXPECT_FALSE(p.headset);
    EXPECT_NE(p.reason.find("could not be started"), std::string::npos) << p.reason;
    EXPECT_NE(p.reason.find(broken.string()), std::string::npos) << p.reason;
}

TEST_F(RuntimeProbe, TheSimulatorRuntimeHasAHeadset) {
    nameRuntime(FA_XR_SIMULATOR_MANIFEST);
    const xr::RuntimeProbe p = xr::probeRuntime(search);
    EXPECT_TRUE(p.headset) << p.reason;
    EXPECT_NE(p.runtime.find("simulator"), std::string::npos) << p.runtime;
}

}  // namespace
}  // namespace fa
