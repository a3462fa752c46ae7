#include "sandbox/panels/ControlPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace tether::sandbox {

namespace {

// A combo box over names; returns true when the user picked a different one.
bool nameCombo(const char* label, std::string& current, const std::vector<std::string>& names) {
  bool changed = false;
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& name : names) {
      const bool selected = name == current;
      if (ImGui::Selectable(name.c_str(), selected) && !selected) {
        current = name;
        changed = true;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

// The same for a setting with named choices (SolverSettings.h).
template <class Enum, size_t N>
bool choiceCombo(const char* label, Enum& current, const std::array<std::pair<Enum, const char*>, N>& names) {
  std::string name = nameOf(current, names);
  std::vector<std::string> list;
  for (const auto& choice : names) list.emplace_back(choice.second);
  if (!nameCombo(label, name, list)) return false;
  current = choiceNamed(name, names).value_or(current);
  return true;
}

}  // namespace

void drawControlPanel(ViewControls& c, const ViewStatus& status, const std::vector<std::string>& sceneIds,
                      const std::vector<std::string>& solverNames, float x, float y, float width, float height,
                      const std::function<void()>& history, const std::function<void()>& more) {
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
  // The scroll bar always there: the panel keeps its layout as lines come and go (a
  // recording's frames stay the same picture while paused).
  ImGui::Begin("Tether", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_AlwaysVerticalScrollbar);

  std::string scene = status.sceneId;
  if (nameCombo("scene", scene, sceneIds)) c.sceneRequest = scene;
  ImGui::Text("%s (%dD)", status.sceneName.c_str(), status.dimension);
  ImGui::Text("t = %.3f s   step %ld", status.time, status.step);
  ImGui::Text("max |C| = %.3g   energy %.4g J", status.maxError, status.energy);
  if (!status.message.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1.0f), "%s", status.message.c_str());
  if (!status.keys.empty()) ImGui::TextWrapped("%s", status.keys.c_str());

  ImGui::Separator();
  if (ImGui::Button(c.playing ? "Pause" : "Play")) c.playing = !c.playing;
  ImGui::SameLine();
  if (ImGui::Button("Step")) ++c.stepRequests;
  ImGui::SameLine();
  if (ImGui::Button("Restart")) c.restartRequested = true;
  ImGui::SameLine();
  if (ImGui::Button("Frame")) c.reframeRequested = true;
  ImGui::SliderFloat("speed", &c.speed, 0.05f, 8.0f, "%.2f x real time", ImGuiSliderFlags_Logarithmic);
  if (status.behind) ImGui::TextColored(ImVec4(0.75f, 0.35f, 0.0f, 1.0f), "slower than that: the steps take too long");
  if (!status.recording.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1.0f), "recording to %s (V stops)", status.recording.c_str());
  if (history) history();

  ImGui::Separator();
  ImGui::TextUnformatted("Solver (applies from the next step)");
  if (nameCombo("solver", c.solver.type, solverNames)) c.solverChanged = true;
  c.solverChanged |= ImGui::SliderInt("iterations", &c.solver.iterations, 0, 100);
  c.solverChanged |= ImGui::SliderInt("substeps", &c.solver.substeps, 1, 32);
  float beta = float(c.solver.beta);
  if (ImGui::SliderFloat("beta", &beta, 0.0f, 1.0f, "%.3f")) {
    c.solver.beta = beta;
    c.solverChanged = true;
  }
  c.solverChanged |= ImGui::Checkbox("warm start", &c.solver.warmStart);
  ImGui::SameLine();
  c.solverChanged |= ImGui::Checkbox("accumulate", &c.solver.accumulate);
  if (c.solver.type == "direct") c.solverChanged |= ImGui::Checkbox("project positions", &c.solver.projectPositions);
  c.solverChanged |= choiceCombo("order", c.solver.order, rowOrderNames);
  c.solverChanged |= choiceCombo("stabilisation", c.solver.stabilisation, stabilisationNames);
  if (c.solver.type == "avbd") {
    float alpha = float(c.solver.avbdAlpha), gamma = float(c.solver.avbdGamma);
    float logBeta = float(std::log10(std::max(c.solver.avbdBeta, 1.0)));
    if (ImGui::SliderFloat("AVBD alpha", &alpha, 0.0f, 1.0f, "%.3f")) {
      c.solver.avbdAlpha = alpha;
      c.solverChanged = true;
    }
    if (ImGui::SliderFloat("AVBD log10 beta", &logBeta, 0.0f, 10.0f, "%.1f")) {
      c.solver.avbdBeta = std::pow(10.0, double(logBeta));
      c.solverChanged = true;
    }
    if (ImGui::SliderFloat("AVBD gamma", &gamma, 0.0f, 1.0f, "%.3f")) {
      c.solver.avbdGamma = gamma;
      c.solverChanged = true;
    }
  }

  ImGui::Separator();
  int colourBy = int(c.draw.colourBy);
  ImGui::TextUnformatted("Colour constraints by");
  ImGui::RadioButton("type", &colourBy, int(ColourBy::Type));
  ImGui::SameLine();
  ImGui::RadioButton("|C|", &colourBy, int(ColourBy::Error));
  ImGui::SameLine();
  ImGui::RadioButton("|lambda|", &colourBy, int(ColourBy::Impulse));
  c.draw.colourBy = ColourBy(colourBy);
  ImGui::Checkbox("body names", &c.draw.bodyLabels);
  ImGui::SameLine();
  ImGui::Checkbox("constraint values", &c.draw.constraintLabels);
  ImGui::Checkbox("overlay", &c.draw.overlay);
  ImGui::TextWrapped("drag: %s, on a body: grab it; wheel: zoom; space: play; S: step; B: step back; R: restart; "
                     "V: record; L: reload the scene file",
                     status.dimension == 3 ? "orbit, right drag: pan" : "pan");
  if (more) more();
  ImGui::End();
}

}  // namespace tether::sandbox
