#pragma once
// `session --profile FILE`: a user who calibrated before. The profile is loaded instead of
// calibrating (cli.md: "--profile skips calibration and goes to the exercises"); headless, the
// simulated user wears the devices the profile names and does the exercises with the avatar
// fitted from the profile.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "humanoid.h"
#include "profile.h"
#include "recording.h"
#include "simulated_body.h"

namespace fa {

// The simulated user's arms exercise and then its legs exercise (one second apart, one
// recording), wearing the devices the profile names: the same hardware as last time.
struct SimulatedExercises {
    Recording arms, legs;  // each from its own start
    Recording both;        // arms, then legs from `legsStart`
    double legsStart = 0;
};
SimulatedExercises simulateExercises(const Profile& profile, const SimulatedBody& body, std::uint64_t seed = 1);

// What a loaded profile holds, line by line, as the session prints it.
std::vector<std::string> describeProfile(const Profile& profile);

// The plausibility warnings, each ending in the exact command that repeats its step
// ("...; repeat step 2a, arm circles: fitted-avatars session --profile P.json --redo 2a").
std::vector<std::string> plausibilityLines(const Profile& profile, const std::filesystem::path& profilePath);

// "loaded FILE, skipping calibration", then describeProfile's lines and the plausibility
// lines, on stdout: what every session from a profile says first (headless and in the window).
void printLoadedProfile(const Profile& profile, const std::filesystem::path& file);
// Step 3 for `avatar` (fitted), its uniform scale and each chain, on stdout.
void printFittedAvatar(const Profile& profile, const Skeleton& avatar, const std::string& avatarName);
// Why the window's embodiment exercises cannot run with the profile at `file` (they drive the
// avatar with the measured walk-in offsets, EmbodimentExercises): no walk-in, or no T-pose
// record, each with the command that mends it. None where they can.
std::optional<std::string> whyNoExercisesInWindow(const Profile& profile, const std::filesystem::path& file);

struct ProfileSessionOptions {
    std::filesystem::path profile;  // the profile to load
    std::filesystem::path out;      // recording.csv and the pictures
    std::string avatarName;
    SimulatedBody body;
    std::uint64_t seed = 1;  // which simulated user (FITTED_AVATARS_SIM_SEED)
    bool springBones = true; // --spring-bones: the avatar's hair and skirts swing in the pictures
    // Called with the exercises' recording once it is written, before the pictures (session
    // --vmc streams it); may be empty.
    std::function<void(const Profile&, const Skeleton& avatar, const Recording&)> exercisesRecorded;
};

// Prints what it loaded, fits the avatar, records the simulated user's arms and legs exercises
// into out/recording.csv and draws the pictures the profile allows. Returns the exit status
// (1 when there is no Vulkan device for the pictures); InputError for a bad profile.
int runProfileSession(const ProfileSessionOptions& options);

}  // namespace fa
