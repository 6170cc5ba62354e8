#pragma once
// `study --desktop`: one participant's part of the study (study_session.h) in a desktop window,
// over the study's core (study_run.h), which has the order, the avatars and the rows.
// The four conditions in the participant's row of the Latin square; in each the avatar is
// switched (SA, or DA made for them as `study` makes it) and fitted as the condition says
// (uniform or fitted), the simulated user does the embodiment exercises in front of the mirror
// (embodiment_exercises.h: free movement, touch prompts, basketball), then the embodiment
// questionnaire is answered with the mouse (questionnaire_panel.h), and the response goes to the
// study's CSV as `study` writes it (recordResponse). Where no window can be opened (no display,
// no Vulkan device that presents) `headless` runs instead, said so on stdout.
//
// Environment (app/README.md, "The study flow"):
//   FITTED_AVATARS_SIM_PACE=fast             0.2 s of the simulated user per frame, not the clock's
//   FITTED_AVATARS_STUDY_ANSWERS=simulated   the simulated participant answers each item itself,
//                                            one a frame, with the study's modelled answers
//   FITTED_AVATARS_WINDOW=WxH                the window's size (default 1280x720)
//   FA_VULKAN_VALIDATION=1                   the Khronos validation layer on; any message fails the run
#include <filesystem>
#include <functional>

#include "embodiment_exercises.h"
#include "study_session.h"

namespace fa {

// Exit status: 0 when all four conditions were answered and saved; 1 when the window was closed
// before (what was answered by then is saved) or the validation layer reported something.
// Throws InputError for a profile without the walk-in or a bad environment value.
// springBones: the conditions' avatars' spring bones swing in the mirror (--spring-bones).
int runDesktopStudy(const StudyParticipant& participant, const std::filesystem::path& csv,
                    const std::filesystem::path& dir, const std::function<int()>& headless, bool springBones);

// The exercises of one condition: shorter than the session's (four conditions in a row).
ExercisePlan studyExercisePlan(ScalingMethod method);

}  // namespace fa
