#pragma once
// Where the mirror's glass lies in a camera's picture, for the renderer's scissors (renderer.h's
// mirror steps): as fractions of the picture's width and height from its top-left corner,
// (x0, y0, x1, y1).
#include <glm/glm.hpp>

#include "camera.h"

namespace fa::render {

// Where the glass lies in the camera's picture, as fractions of its width and height from the
// top-left corner (x0, y0, x1, y1): the reflection is only ever seen through the glass (the
// stencil), so its steps are scissored to this and the rasteriser skips the rest of the
// picture. The whole picture when a corner is behind the eye (the bound would not hold).
glm::vec4 glassOnScreen(const Camera& camera, const Mirror& m);

// An upright rectangle inside the glass's outline on screen (fractions as glassOnScreen's; the
// renderer takes two pixels off each side): there the glass, drawn in step 3 with its depth,
// hides everything behind its plane, so step 4 draws the room there clipped to the user's side
// of the plane, and lavapipe rasterises none of the wall behind the mirror only to fail its
// depth test.
// Empty (x1 <= x0) where no such rectangle is sure: the eye behind the glass or level with it
// (the glass is culled), a corner behind the eye or nearer than the near plane (an eye leaning
// into the glass: the near plane cuts it), an orthographic camera, a glass turned so far
// on screen (a rolled head) that the candidate's corners leave its outline.
glm::vec4 glassInsideOnScreen(const Camera& camera, const Mirror& m);

}  // namespace fa::render
