#include "desktop_chooser.h"

#include "desktop_panel.h"

namespace fa {

AvatarChooserPanel::AvatarChooserPanel(const std::string& name, Avatar avatar, double idleSeconds)
    : choice_(name, std::move(avatar)), clock_{idleSeconds} {}

AvatarChooserPanel::Outcome AvatarChooserPanel::frame(double elapsed, float panelWidth, float windowHeight) {
    Outcome out;
    out.avatarChanged = choice_.finishBuild();  // a build that ended since the last frame
    const ChooserInput in = drawAvatarChooser(choice_.name(), choice_.building(), AvatarChoice::presets(),
                                              choice_.error(), clock_.left(elapsed), typedPath_.data(),
                                              typedPath_.size(), panelWidth, windowHeight);
    clock_.touched = clock_.touched || in.touched;
    if (in.choose && *in.choose != choice_.name()) choice_.startBuild(*in.choose);
    // Never while building: the session starts on the avatar the panel shows.
    out.started = choice_.building().empty() && (in.start || clock_.left(elapsed) == 0.0);
    return out;
}

}  // namespace fa
