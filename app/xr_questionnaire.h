#pragma once
// The headset's in-scene panel as the live session (`session --xr`) uses it: beside the mirror
// (panel_layout.h), its ImGui frames drawn into the graphics plugin's ScenePanel or, headless,
// laid out and clicked without drawing (panel_ui.h): the same questionnaire. While calibrating it
// shows the step's title, instruction and progress in large text, the desktop guide panel's
// words and drawing (guide_text.h, drawGuidePanel); it takes no trigger then. Once the session
// gives it its turn, it shows the embodiment questionnaire (questionnaire.h): the eleven items,
// each answered 1-7 by pointing a controller at the answer and pulling the trigger
// (xr_panel_pointer.h), then "done"; the response is scored as the paper does and added to
// OUT/questionnaire.csv the way the desktop session adds it (recordResponse), the scores shown.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "calibration_flow.h"
#include "questionnaire.h"
#include "scene.h"
#include "panel_layout.h"
#include "panel_ui.h"
#include "xr_input.h"
#include "xr_chooser.h"
#include "xr_panel_pointer.h"

namespace fa {

class HeadsetPanel {
public:
    // `filed`: the CSV row's participant, order, condition and avatar (its answers are the
    // panel's); `csv`: the file the row goes into (recordResponse).
    HeadsetPanel(PanelUi& panel, std::filesystem::path csv, QuestionnaireResponse filed, CalibrationLog print);

    // One frame. flow: the calibration, nullptr where the session skipped it (--profile). paused: why the session is paused, empty when it is not. facing: the pose the
    // mirror stands before (LiveStage::Moment::facing), which places the panel. devices: as
    // DeviceSource::lastRead() has them. questionnaireTurn: the questionnaire's turn has come
    // (calibrated, and what the session shows before it is over). Adds the panel and the
    // pointers to `out_scene`.
    void frame(const CalibrationFlow* flow, const std::string& paused, const Pose& facing,
               const std::array<xr::DeviceState, kUserPathCount>& devices, bool questionnaireTurn, double dt,
               render::RenderScene& out_scene);
    // The questionnaire has been answered and saved (or refused, said on stderr), and its
    // scores shown for a moment.
    bool finished() const { return finished_; }
    // The avatar chooser (xr_chooser.h) shown while step 1 waits, pointed at without the
    // trigger; null for none. It must outlive the panel's frames.
    void setChooser(HeadsetAvatarChooser* chooser) { chooser_ = chooser; }
    // Step 4's top view (the paper's Fig. 9) under its instruction, each frame it is given;
    // none: not shown (outside step 4, or headless, where no avatar waits).
    void setWalkinTopView(std::optional<WalkinTopViewScene> view) { topView_ = std::move(view); }
    // The CSV row's participant, order, condition and avatar, where the chooser changed them.
    void refile(QuestionnaireResponse filed) { filed_ = std::move(filed); }
    // "done" was clicked: the answers are scored (and saved, or refused); from this frame on.
    bool submitted() const { return scores_.has_value(); }
    // Submitted and its row written to the CSV.
    bool saved() const { return saved_; }
    const Answers& answers() const { return answers_; }

private:
    void drawQuestionnaire();
    void submit();

    PanelUi& panel_;
    std::filesystem::path csv_;
    QuestionnaireResponse filed_;
    CalibrationLog print_;
    PanelPointer pointer_;
    HeadsetAvatarChooser* chooser_ = nullptr;
    std::optional<WalkinTopViewScene> topView_;
    Answers answers_{};
    std::optional<EmbodimentScores> scores_;
    std::string savedTo_;
    double shownFor_ = 0;  // seconds the scores have been shown
    bool finished_ = false;
    bool saved_ = false;
};

}  // namespace fa
