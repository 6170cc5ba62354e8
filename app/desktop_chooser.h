#pragma once
// The avatar chooser's frames in the desktop window, before step 1 (issue 7): the panel drawn
// (desktop_panel.h), what the mouse did in it acted on (desktop_session_choice.h). A preset
// chosen is built on a thread of its own, so the window keeps drawing while it is made
// ("building the avatar..." in the panel); the avatar is taken, or the failure shown, on the
// render thread when the build ends.
#include <array>
#include <string>

#include "desktop_session_choice.h"

namespace fa {

class AvatarChooserPanel {
public:
    // Starts on `name` (the command line's --avatar, already loaded as `avatar`), starting the
    // session by itself after `idleSeconds` untouched.
    AvatarChooserPanel(const std::string& name, Avatar avatar, double idleSeconds);

    struct Outcome {
        bool avatarChanged = false;  // choice().avatar() is a new one from this frame on
        bool started = false;        // Start pressed, or the idle seconds over: on to step 1
    };
    // Inside an ImGui frame (WindowTarget::beginUi). elapsed: seconds since the chooser opened;
    // panelWidth: pixels on the window's left.
    Outcome frame(double elapsed, float panelWidth, float windowHeight);

    const AvatarChoice& choice() const { return choice_; }

private:
    AvatarChoice choice_;
    ChooserClock clock_;
    std::array<char, 512> typedPath_{};
};

}  // namespace fa
