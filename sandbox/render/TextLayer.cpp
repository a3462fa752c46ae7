#include "sandbox/render/TextLayer.h"

#include <imgui.h>


#include "sandbox/render/ColourMap.h"
#include "sandbox/render/DisplayNumber.h"

namespace tether::render {

namespace {

ImU32 packed(const Colour& c, float alpha = 1.0f) {
  return IM_COL32(int(c.r * 255.0f + 0.5f), int(c.g * 255.0f + 0.5f), int(c.b * 255.0f + 0.5f),
                  int(c.a * alpha * 255.0f + 0.5f));
}

void drawLabels(ImDrawList* target, const DrawList& list, const Camera& camera, int width, int height) {
  const float pad = 2.0f;
  for (const Label& label : list.labels) {
    Eigen::Vector2f pixel;
    if (!camera.project(label.anchor, width, height, pixel)) continue;
    const ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    const ImVec2 topLeft(pixel.x() - 0.5f * size.x, pixel.y() - size.y - 6.0f);
    target->AddRectFilled(ImVec2(topLeft.x - pad, topLeft.y - pad),
                          ImVec2(topLeft.x + size.x + pad, topLeft.y + size.y + pad), IM_COL32(255, 255, 255, 190), 3.0f);
    target->AddText(topLeft, packed(label.colour), label.text.c_str());
  }
}

void drawOverlay(ImDrawList* target, const DrawList& list) {
  if (list.overlayLines.empty()) return;
  const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
  float widest = 0.0f;
  for (const std::string& line : list.overlayLines) widest = std::max(widest, ImGui::CalcTextSize(line.c_str()).x);
  const ImVec2 origin(12.0f, 12.0f);
  const float pad = 8.0f;
  target->AddRectFilled(ImVec2(origin.x - pad, origin.y - pad),
                        ImVec2(origin.x + widest + pad, origin.y + lineHeight * float(list.overlayLines.size()) + pad),
                        IM_COL32(255, 255, 255, 215), 5.0f);
  for (size_t i = 0; i < list.overlayLines.size(); ++i) {
    target->AddText(ImVec2(origin.x, origin.y + lineHeight * float(i)), IM_COL32(20, 24, 32, 255),
                    list.overlayLines[i].c_str());
  }
}

// A vertical colour bar with the range's ends labelled, in the bottom right corner.
void drawLegend(ImDrawList* target, const Legend& legend, int width, int height) {
  if (!legend.visible) return;
  const float lineHeight = ImGui::GetTextLineHeight();
  const float barWidth = lineHeight, barHeight = std::min(10.0f * lineHeight, 0.45f * float(height));
  const std::string top = displayNumber(legend.maximum), bottom = displayNumber(legend.minimum);
  const float textWidth = std::max({ImGui::CalcTextSize(top.c_str()).x, ImGui::CalcTextSize(bottom.c_str()).x,
                                    ImGui::CalcTextSize(legend.title.c_str()).x - barWidth - 6.0f});
  const float pad = 8.0f;
  const ImVec2 barMin(float(width) - 2.0f * pad - textWidth - barWidth - 6.0f, float(height) - 2.0f * pad - barHeight);
  const ImVec2 barMax(barMin.x + barWidth, barMin.y + barHeight);
  target->AddRectFilled(ImVec2(barMin.x - pad, barMin.y - lineHeight - 2.0f * pad),
                        ImVec2(float(width) - pad, barMax.y + pad), IM_COL32(255, 255, 255, 215), 5.0f);
  target->AddText(ImVec2(barMin.x, barMin.y - lineHeight - pad), IM_COL32(20, 24, 32, 255), legend.title.c_str());
  const int bands = 32;
  for (int i = 0; i < bands; ++i) {
    const float t0 = float(i) / float(bands), t1 = float(i + 1) / float(bands);
    target->AddRectFilledMultiColor(ImVec2(barMin.x, barMax.y - t1 * barHeight), ImVec2(barMax.x, barMax.y - t0 * barHeight),
                                    packed(colourMap(t1)), packed(colourMap(t1)), packed(colourMap(t0)),
                                    packed(colourMap(t0)));
  }
  target->AddRect(barMin, barMax, IM_COL32(60, 60, 60, 255));
  target->AddText(ImVec2(barMax.x + 6.0f, barMin.y - 0.2f * lineHeight), IM_COL32(20, 24, 32, 255), top.c_str());
  target->AddText(ImVec2(barMax.x + 6.0f, barMax.y - 0.8f * lineHeight), IM_COL32(20, 24, 32, 255), bottom.c_str());
}

}  // namespace

void drawTextLayer(ImDrawList* target, const DrawList& list, const Camera& camera, int width, int height) {
  drawLabels(target, list, camera, width, height);
  drawOverlay(target, list);
  drawLegend(target, list.legend, width, height);
}

}  // namespace tether::render
