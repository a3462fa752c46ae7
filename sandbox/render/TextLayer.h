#pragma once
// The text of a frame, drawn with Dear ImGui: labels at their anchors' projections
// (inside the scene's part of the frame), the overlay lines in a strip along the top and
// the legend in a strip along the bottom, where FrameLayout puts them for this frame's
// size (the camera is framed clear of both strips: drawing/FrameView.h).

#include "sandbox/render/Camera.h"
#include "sandbox/render/DrawList.h"
#include "sandbox/render/FrameLayout.h"

struct ImDrawList;

namespace tether::render {

void drawTextLayer(ImDrawList* target, const DrawList& list, const Camera& camera, int width, int height);

}  // namespace tether::render
