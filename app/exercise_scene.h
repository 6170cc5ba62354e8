#pragma once
// What the embodiment exercises put into a scene, for any camera: in the basketball game the
// ball (red for the left hand, blue for the right, basketball_game.h) and the basket's orange
// rim; during the touch prompts, where asked, a sphere on the avatar's joint to touch in the
// colour of the hand to touch it with (the headset has no panel to read the prompt on yet).
#include "embodiment_exercises.h"
#include "scene.h"

namespace fa {

void addExerciseProps(const EmbodimentExercises& exercises, render::RenderScene& scene, bool promptSphere);

}  // namespace fa
