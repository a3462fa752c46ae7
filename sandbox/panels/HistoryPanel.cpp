#include "sandbox/panels/HistoryPanel.h"

#include <imgui.h>

#include <algorithm>

namespace tether::sandbox {

HistoryRequest drawHistoryPanel(const HistoryStatus& status) {
  HistoryRequest request;
  if (status.oldestStep < 0) return request;
  ImGui::BeginDisabled(status.insideStep);
  const bool canGoBack = status.currentStep > status.oldestStep && status.currentStep - 1 <= status.newestStep;
  ImGui::BeginDisabled(!canGoBack);
  if (ImGui::Button("Back")) request.restoreStep = status.currentStep - 1;
  ImGui::EndDisabled();
  ImGui::SameLine();
  // The slider scrubs the kept steps; the world follows it (paused) as it moves.
  int step = int(std::clamp(status.currentStep, status.oldestStep, status.newestStep));
  if (ImGui::SliderInt("history", &step, int(status.oldestStep), int(status.newestStep), "step %d") &&
      long(step) != status.currentStep) {
    request.restoreStep = step;
  }
  ImGui::EndDisabled();
  if (status.insideStep) ImGui::TextWrapped("inside a step: finish it (Step frame) to go back");
  ImGui::TextDisabled("kept: steps %ld to %ld, %.1f of %.0f MB", status.oldestStep, status.newestStep,
                      double(status.bytes) / (1 << 20), double(status.budget) / (1 << 20));
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Play from an earlier step: the same run again, bit for bit (or change a setting first)");
  }
  return request;
}

}  // namespace tether::sandbox
