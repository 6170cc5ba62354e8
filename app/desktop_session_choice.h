#pragma once
// The desktop window's choices around the calibration (issue 7): the avatar, before step 1
// (the ten presets or a file), and a step to redo once calibrated. What was chosen and why a
// choice failed; the panel draws them (desktop_panel.h), the session acts on them.
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"
#include "calibration_flow.h"

namespace fa {

class AvatarChoice {
public:
    // Starts on `nameOrFile` (the command line's --avatar, already loaded as `avatar`).
    AvatarChoice(std::string nameOrFile, Avatar avatar);

    // Waits for a build still going (its result is dropped, not taken).
    ~AvatarChoice();
    AvatarChoice(const AvatarChoice&) = delete;
    AvatarChoice& operator=(const AvatarChoice&) = delete;

    // A preset's name or a .glb, .gltf or .vrm file, built here and now. False when it cannot
    // be loaded: error() then names it and why, and the avatar chosen before stays.
    bool choose(const std::string& nameOrFile);

    // The same, built on a thread of its own: a preset's mesh takes seconds (make-avatar's
    // code), and the window keeps drawing meanwhile. False, with error(), when nothing is named
    // or a build is still going; the avatar chosen before stays until finishBuild takes the new.
    bool startBuild(const std::string& nameOrFile);
    // Each frame: true once the build started has ended with the avatar, now avatar() and
    // name(); on a failure, error() names it and the old choice stays. False while building.
    bool finishBuild();
    // The name or file being built, empty when none is.
    const std::string& building() const { return buildingName_; }

    const Avatar& avatar() const { return avatar_; }
    const std::string& name() const { return name_; }
    const std::string& error() const { return error_; }
    static const std::vector<std::string>& presets();  // the ten, as make-avatar names them

private:
    std::string name_;
    Avatar avatar_;  // one object throughout: the session and the renderers point at it
    std::string error_;
    std::string buildingName_;
    std::future<Avatar> build_;  // resolveAvatar's result or its exception, from its thread
};

// When the chooser starts the session by itself: after `idleSeconds` with nobody touching it,
// so the main job runs through unattended; never once someone has (they press Start).
struct ChooserClock {
    double idleSeconds = 10;
    bool touched = false;
    // Seconds left at `elapsed`; nullopt once touched (waits for Start).
    std::optional<double> left(double elapsed) const;
};

// The steps a calibrated user may redo from the window, as --redo names them: 1, 2a, 2b, 2c, 4.
const std::vector<std::pair<std::string, CalibrationStep>>& redoableSteps();

}  // namespace fa
