#pragma once
// The text of a frame, drawn with Dear ImGui over the scene: labels at their anchors'
// projections, the overlay lines (top left) and the colour legend (bottom right).

#include "sandbox/render/Camera.h"
#include "sandbox/render/DrawList.h"

struct ImDrawList;

namespace tether::render {

void drawTextLayer(ImDrawList* target, const DrawList& list, const Camera& camera, int width, int height);

}  // namespace tether::render
