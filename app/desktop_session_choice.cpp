#include "desktop_session_choice.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <utility>

#include "avatar_source.h"
#include "error.h"
#include "guided_session.h"
#include "procedural_avatar.h"

namespace fa {

AvatarChoice::AvatarChoice(std::string nameOrFile, Avatar avatar) : name_(std::move(nameOrFile)), avatar_(std::move(avatar)) {}

AvatarChoice::~AvatarChoice() {
    if (build_.valid()) build_.wait();  // std::async's future would wait too; said here
}

bool AvatarChoice::choose(const std::string& nameOrFile) {
    if (!startBuild(nameOrFile)) return false;
    build_.wait();
    return finishBuild();
}

bool AvatarChoice::startBuild(const std::string& nameOrFile) {
    if (build_.valid()) {
        error_ = "still building the avatar " + buildingName_ + ": choose again when it is done";
        return false;
    }
    if (nameOrFile.empty()) {
        error_ = "no avatar named: choose a preset or give a file's path";
        return false;
    }
    // The worker gets its own copy of the name and touches nothing of this object: what it
    // makes comes back only through the future, taken on the caller's thread.
    build_ = std::async(std::launch::async, [nameOrFile] { return resolveAvatar(nameOrFile); });
    buildingName_ = nameOrFile;
    return true;
}

bool AvatarChoice::finishBuild() {
    if (!build_.valid() || build_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
    const std::string name = std::exchange(buildingName_, std::string());
    try {
        avatar_ = build_.get();
    } catch (const InputError& e) {  // a missing or broken file: said, the old choice kept
        error_ = e.what();
        return false;
    } catch (const std::exception& e) {  // anything else the build threw: said in the panel too
        error_ = "cannot build the avatar " + name + ": " + e.what();
        return false;
    }
    name_ = name;
    error_.clear();
    return true;
}

const std::vector<std::string>& AvatarChoice::presets() { return presetNames(); }

std::optional<double> ChooserClock::left(double elapsed) const {
    if (touched) return std::nullopt;
    return std::max(0.0, idleSeconds - elapsed);
}

const std::vector<std::pair<std::string, CalibrationStep>>& redoableSteps() {
    static const std::vector<std::pair<std::string, CalibrationStep>> steps = [] {
        std::vector<std::pair<std::string, CalibrationStep>> out;
        for (const char* label : {"1", "2a", "2b", "2c", "4"}) out.emplace_back(label, *parseRedoStep(label));
        return out;
    }();
    return steps;
}

}  // namespace fa
