#include "sandbox/render/TextLayer.h"

#include <imgui.h>

#include <cfloat>

#include "sandbox/render/ColourMap.h"
#include "sandbox/render/DisplayNumber.h"

namespace tether::render {

namespace {

const ImU32 stripColour = IM_COL32(255, 255, 255, 255);
const ImU32 stripEdgeColour = IM_COL32(196, 200, 208, 255);
const ImU32 textColour = IM_COL32(20, 24, 32, 255);

ImU32 packed(const Colour& c, float alpha = 1.0f) {
  return IM_COL32(int(c.r * 255.0f + 0.5f), int(c.g * 255.0f + 0.5f), int(c.b * 255.0f + 0.5f),
                  int(c.a * alpha * 255.0f + 0.5f));
}

ImVec2 textSize(const FrameLayout& layout, const std::string& text) {
  return ImGui::GetFont()->CalcTextSizeA(layout.fontPixels, FLT_MAX, 0.0f, text.c_str());
}

void addText(ImDrawList* target, const FrameLayout& layout, ImVec2 at, ImU32 colour, const std::string& text) {
  target->AddText(ImGui::GetFont(), layout.fontPixels, at, colour, text.c_str());
}

void pushClip(ImDrawList* target, const PixelRect& rect) {
  target->PushClipRect(ImVec2(rect.left, rect.top), ImVec2(rect.right, rect.bottom), true);
}

// A strip of the frame's own: an opaque band with a line along the edge it shares with
// the scene.
void drawStrip(ImDrawList* target, const PixelRect& strip, bool edgeBelow) {
  target->AddRectFilled(ImVec2(strip.left, strip.top), ImVec2(strip.right, strip.bottom), stripColour);
  const float y = edgeBelow ? strip.bottom - 0.5f : strip.top + 0.5f;
  target->AddLine(ImVec2(strip.left, y), ImVec2(strip.right, y), stripEdgeColour);
}

// The labels at their anchors' projections, inside the scene's part of the frame.
void drawLabels(ImDrawList* target, const DrawList& list, const Camera& camera, const FrameLayout& layout) {
  const float pad = 2.0f;
  pushClip(target, layout.scene);
  for (const Label& label : list.labels) {
    Eigen::Vector2f pixel;
    if (!camera.project(label.anchor, layout.width, layout.height, pixel)) continue;
    const ImVec2 size = textSize(layout, label.text);
    const ImVec2 topLeft(pixel.x() - 0.5f * size.x, pixel.y() - size.y - 6.0f);
    target->AddRectFilled(ImVec2(topLeft.x - pad, topLeft.y - pad),
                          ImVec2(topLeft.x + size.x + pad, topLeft.y + size.y + pad), IM_COL32(255, 255, 255, 190), 3.0f);
    addText(target, layout, topLeft, packed(label.colour), label.text);
  }
  target->PopClipRect();
}

// The text of one line of a strip, vertically centred in row `row`.
ImVec2 rowStart(const FrameLayout& layout, const PixelRect& strip, int row, float x) {
  return ImVec2(x, strip.top + layout.padding + float(row) * layout.lineHeight +
                       0.5f * (layout.lineHeight - layout.fontPixels));
}

void drawOverlay(ImDrawList* target, const DrawList& list, const FrameLayout& layout) {
  if (list.overlayLines.empty() || layout.overlay.empty()) return;
  drawStrip(target, layout.overlay, true);
  pushClip(target, layout.overlay);
  for (size_t i = 0; i < list.overlayLines.size(); ++i) {
    addText(target, layout, rowStart(layout, layout.overlay, int(i), layout.padding), textColour, list.overlayLines[i]);
  }
  target->PopClipRect();
}

// A horizontal colour bar: its title, the low end's value, the bar, the high end's value.
void drawColourBar(ImDrawList* target, const Legend& legend, const FrameLayout& layout) {
  const PixelRect& strip = layout.legend;
  const float gap = 0.6f * layout.fontPixels;
  float x = layout.padding;
  addText(target, layout, rowStart(layout, strip, 0, x), textColour, legend.title);
  x += textSize(layout, legend.title).x + 2.0f * gap;
  const std::string low = displayNumber(legend.minimum), high = displayNumber(legend.maximum);
  addText(target, layout, rowStart(layout, strip, 0, x), textColour, low);
  x += textSize(layout, low).x + gap;
  const float barWidth = std::round(std::clamp(0.3f * float(layout.width), 4.0f * layout.fontPixels, 24.0f * layout.fontPixels));
  const float barHeight = std::round(0.75f * layout.fontPixels);
  const float barTop = std::round(strip.top + layout.padding + 0.5f * (layout.lineHeight - barHeight));
  const ImVec2 barMin(x, barTop), barMax(x + barWidth, barTop + barHeight);
  const int bands = 32;
  for (int i = 0; i < bands; ++i) {
    const float t0 = float(i) / float(bands), t1 = float(i + 1) / float(bands);
    target->AddRectFilledMultiColor(ImVec2(barMin.x + t0 * barWidth, barMin.y), ImVec2(barMin.x + t1 * barWidth, barMax.y),
                                    packed(colourMap(t0)), packed(colourMap(t1)), packed(colourMap(t1)),
                                    packed(colourMap(t0)));
  }
  target->AddRect(barMin, barMax, IM_COL32(60, 60, 60, 255));
  addText(target, layout, rowStart(layout, strip, 0, barMax.x + gap), textColour, high);
}

// Named colours in a grid: a round swatch and the name.
void drawEntries(ImDrawList* target, const Legend& legend, const FrameLayout& layout) {
  const PixelRect& strip = layout.legend;
  const float radius = 0.38f * layout.fontPixels;
  for (size_t i = 0; i < legend.entries.size(); ++i) {
    const int column = int(i) % layout.legendColumns, row = int(i) / layout.legendColumns;
    const ImVec2 text = rowStart(layout, strip, row, layout.padding + float(column) * layout.legendEntryWidth);
    const ImVec2 centre(text.x + radius, text.y + 0.5f * layout.fontPixels);
    target->AddCircleFilled(centre, radius, packed(legend.entries[i].colour), 16);
    target->AddCircle(centre, radius, IM_COL32(60, 60, 60, 255), 16);
    addText(target, layout, ImVec2(text.x + 2.0f * radius + 0.4f * layout.fontPixels, text.y), textColour,
            legend.entries[i].name);
  }
}

void drawLegend(ImDrawList* target, const Legend& legend, const FrameLayout& layout) {
  if (!legend.visible || layout.legend.empty()) return;
  drawStrip(target, layout.legend, false);
  pushClip(target, layout.legend);
  if (legend.entries.empty()) drawColourBar(target, legend, layout);
  else drawEntries(target, legend, layout);
  target->PopClipRect();
}

}  // namespace

void drawTextLayer(ImDrawList* target, const DrawList& list, const Camera& camera, int width, int height) {
  const FrameLayout layout = layoutFrame(width, height, textNeedsOf(list));
  drawLabels(target, list, camera, layout);
  drawOverlay(target, list, layout);
  drawLegend(target, list.legend, layout);
}

}  // namespace tether::render
