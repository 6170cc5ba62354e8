#include "desktop_session_choice.h"

#include <algorithm>

#include "avatar_source.h"
#include "error.h"
#include "guided_session.h"
#include "procedural_avatar.h"

namespace fa {

AvatarChoice::AvatarChoice(std::string nameOrFile, Avatar avatar) : name_(std::move(nameOrFile)), avatar_(std::move(avatar)) {}

bool AvatarChoice::choose(const std::string& nameOrFile) {
    if (nameOrFile.empty()) {
        error_ = "no avatar named: choose a preset or give a file's path";
        return false;
    }
    try {
        avatar_ = resolveAvatar(nameOrFile);
    } catch (const InputError& e) {  // a missing or broken file: said, the old choice kept
        error_ = e.what();
        return false;
    }
    name_ = nameOrFile;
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
