#pragma once
// The three pictures of a moment (cli.md's `render --view`), built from the devices' poses,
// the avatar's palette and where the user faces:
//   mirror        from the user's eyes (the HMD) toward the mirror, which stands in front of
//                 where they face;
//   first-person  from the HMD, looking where it looks;
//   top           orthographic from above, centred on the root tracker, the user's facing up
//                 the picture, the devices drawn over everything as markers.
// The room and the mirror are placed from the facing pose alone, so every picture of one
// recording shows the same room.
#include <string>
#include <vector>

#include "scene.h"

namespace fa::render {

enum class View { Mirror, FirstPerson, Top };
const char* viewName(View view);  // "mirror", "first-person", "top"

struct Shot {
    RenderScene scene;
    Camera camera;
};

// devices: stage space, by body part. facing: the HMD's pose when the user stood facing the
// mirror (the walk-in). palette: the avatar's, empty for none. aspect: width / height.
Shot stageShot(const PerBodyPart<Pose>& devices, const Pose& facing, std::vector<glm::mat4> palette, View view,
               double aspect);

// What a live session's eyes' scene holds beyond the moment (the exercises' props, the headset's
// panel and its pointers' rays) that a picture of `view` shows too, added to `out_scene`: the
// props in every view; the panel and the rays in the mirror and first-person views (the top view
// sees the upright panel edge on). For the spectator window beside the headset.
void addEyesExtras(const RenderScene& eyes, View view, RenderScene& out_scene);

}  // namespace fa::render
