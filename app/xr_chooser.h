#pragma once
// The avatar chooser in the headset (issue 7: "choose an avatar (the ten presets or a file)"
// first, in the headset as in the window). `session --xr` without --avatar shows it on the
// panel beside the mirror while step 1 waits for its T-pose press: the ten presets in two
// columns (panel_layout.h's chooserEntry), the one in use lit, and that avatar standing in its
// own proportions beside the user in the mirror. Pointing a controller at another entry for
// kChooserDwellSeconds chooses it; the trigger is never the chooser's, since session-flow.md
// gives every press from the T-pose prompt on to the calibration, so the T-pose press itself
// closes the chooser with the avatar chosen (one still being built then is taken when its
// build ends, seconds into step 2). A file is chosen with --avatar, before the session.
//
// A preset's mesh takes seconds to make, so it is built on a thread of its own while the
// headset keeps its frame rate (the entry says "building"); headless only the skeleton is
// made. A build that fails is named on the panel and the avatar before it stays.
#include <future>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "avatar.h"

namespace fa {

class HeadsetAvatarChooser {
public:
    // `current`: the avatar the session starts with (the default one). `meshes`: build the
    // whole avatar (a drawn session), else only its skeleton (headless).
    HeadsetAvatarChooser(std::string current, bool meshes);
    // Waits for a build still going (its result is dropped).
    ~HeadsetAvatarChooser();
    HeadsetAvatarChooser(const HeadsetAvatarChooser&) = delete;
    HeadsetAvatarChooser& operator=(const HeadsetAvatarChooser&) = delete;

    // One frame while open: where a controller's ray meets the panel (panel pixels; none
    // where none does) and the seconds since the last frame. An entry held for the dwell
    // starts its build (one build at a time; pointing goes on counting meanwhile).
    void point(std::optional<glm::dvec2> mouse, double dt);
    // Every frame, open or closed: true when a build ended with its avatar this frame, now
    // takeAvatar()'s and name()'s. A failed one sets error() and keeps the avatar before.
    bool finishBuild();
    // Blocks until a build in flight has ended (finishBuild then says how).
    void waitForBuild();
    // The avatar of the last finished build, once (moved out).
    Avatar takeAvatar();
    // The session could not use the avatar taken (a renderer refused it): `previous` is in use
    // again, and the panel says why.
    void refused(std::string previous, std::string why) {
        name_ = std::move(previous);
        error_ = std::move(why);
    }

    // Step 1 began: no more choices (a build in flight still ends).
    void close() { open_ = false; }
    bool open() const { return open_; }

    const std::string& name() const { return name_; }          // the avatar in use
    const std::string& building() const { return building_; }  // empty when no build runs
    const std::string& error() const { return error_; }
    // The entry pointed at and how far its dwell has come (0..1), -1 for none.
    int hovered() const { return hovered_; }
    double dwellFraction() const;
    static const std::vector<std::string>& entries();  // the ten presets, chooserEntry's order

    // The chooser drawn into the current ImGui frame over the whole panel: the header, the
    // entries, and step 1's title, instruction and status under them, and the pause in red
    // where there is one (xr_chooser_panel.cpp, in the executable).
    void draw(const std::string& stepTitle, const std::string& stepInstruction, const std::string& status,
              const std::string& paused) const;

private:
    std::string name_;
    bool meshes_;
    bool open_ = true;
    int hovered_ = -1;
    double dwell_ = 0;
    bool fired_ = false;  // the hovered entry's dwell already chose (or was the one in use)
    std::string building_, error_;
    std::future<Avatar> build_;
    std::optional<Avatar> built_;
};

}  // namespace fa
