#include "sandbox/panels/TimePlots.h"

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "physics/world/Measures.h"

namespace tether::sandbox {

template <int D>
void TimePlots::record(const World<D>& world) {
  samples_.push_back({world.time(), kineticEnergy(world), potentialEnergy(world), constraintErrors(world).max});
  while (samples_.size() > capacity_) samples_.pop_front();
}

void TimePlots::clear() { samples_.clear(); }

void TimePlots::forgetAfter(double time) {
  while (!samples_.empty() && samples_.back().time > time) samples_.pop_back();
}

void TimePlots::draw() const {
  if (samples_.empty()) {
    ImGui::TextDisabled("(plots start with the first step)");
    return;
  }
  const float width = ImGui::GetContentRegionAvail().x;
  const float height = 3.2f * ImGui::GetTextLineHeightWithSpacing();
  auto plot = [&](const char* label, auto value) {
    std::vector<float> points;
    points.reserve(samples_.size());
    for (const Sample& s : samples_) points.push_back(float(value(s)));
    const auto [low, high] = std::minmax_element(points.begin(), points.end());
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%s  %.4g (%.3g .. %.3g)", label, double(points.back()), double(*low),
                  double(*high));
    ImGui::PlotLines("##plot", points.data(), int(points.size()), 0, overlay, *low, *high > *low ? *high : *low + 1.0f,
                     ImVec2(width, height));
  };
  ImGui::PushID("time plots");
  ImGui::PushID(0);
  plot("kinetic (J)", [](const Sample& s) { return s.kinetic; });
  ImGui::PopID();
  ImGui::PushID(1);
  plot("potential (J)", [](const Sample& s) { return s.potential; });
  ImGui::PopID();
  ImGui::PushID(2);
  plot("total (J)", [](const Sample& s) { return s.kinetic + s.potential; });
  ImGui::PopID();
  ImGui::PushID(3);
  plot("max |C| (m)", [](const Sample& s) { return s.maxError; });
  ImGui::PopID();
  ImGui::PopID();
  ImGui::TextDisabled("the last %zu steps, t = %.2f to %.2f s", samples_.size(), samples_.front().time,
                      samples_.back().time);
}

template void TimePlots::record<2>(const World<2>&);
template void TimePlots::record<3>(const World<3>&);

}  // namespace tether::sandbox
