#include "sandbox/panels/SolverPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace tether::sandbox {

namespace {

enum Column { ConstraintColumn, RowColumn, CColumn, JvColumn, BiasColumn, MassColumn, DeltaColumn, LambdaColumn,
              LowerColumn, UpperColumn, ClampedColumn, ColumnCount,
              // AVBD's own (TraceSink.h), shown under it only
              PenaltyColumn = ColumnCount, ForceColumn, BodyUpdateColumn, AvbdColumnCount };

// The value a column sorts by, for one row.
template <int D>
double sortValue(const World<D>& world, const SolverLab& lab, int row, int column) {
  const Row<D>& r = world.rows()[size_t(row)];
  const RowIterationRecord* last = lab.latest(row);
  switch (column) {
    case RowColumn: return lab.rowInConstraint(row);
    case CColumn: return r.C;
    case JvColumn: return last ? last->jvBefore : 0.0;
    case BiasColumn: return r.bias;
    case MassColumn: return r.effectiveMass;
    case DeltaColumn: return last ? last->deltaLambda : 0.0;
    case LambdaColumn: return r.lambda;
    case LowerColumn: return r.lower;
    case UpperColumn: return r.upper;
    case ClampedColumn: return last && last->clamped ? 1.0 : 0.0;
    case PenaltyColumn: return last ? last->penalty : 0.0;
    case ForceColumn: return last ? last->force : 0.0;
    case BodyUpdateColumn: return last ? last->bodyUpdate : 0.0;
    default: return row;
  }
}

void numberCell(double value) {
  ImGui::TableNextColumn();
  if (std::isinf(value)) ImGui::TextUnformatted(value > 0 ? "inf" : "-inf");
  else ImGui::Text("%.4g", value);
}

}  // namespace

template <int D>
void drawSolverPanel(const World<D>& world, const SolverLab& lab, SolverPanelState& state, PanelPlacement& placement) {
  if (placement.docked) {
    ImGui::SetNextWindowPos(ImVec2(placement.x, placement.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(placement.width, placement.height), ImGuiCond_Always);
  } else {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(10.0f, display.y - 10.0f), ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(std::min(900.0f, display.x * 0.66f), display.y * 0.48f), ImGuiCond_FirstUseEver);
  }
  const bool open = ImGui::Begin("Solver", nullptr, placement.docked ? ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize : 0);
  placement.folded = !open;
  if (!open) {
    ImGui::End();
    return;
  }

  state.stepIteration = ImGui::Button("Step iteration");
  ImGui::SameLine();
  state.stepSubstep = ImGui::Button("Step substep");
  ImGui::SameLine();
  state.stepFrame = ImGui::Button("Step frame");
  ImGui::SameLine();
  state.toggleRun = ImGui::Button(state.running ? "Pause" : "Run");
  const auto& solver = world.settings().solver;
  ImGui::Text("step %ld   substep %d of %d   next phase: %s   iteration %d of %d (%s)", world.stepCount() + 1,
              world.substep() + 1, solver.substeps, stepPhaseName(world.phase()), world.iterationsDone(),
              solver.iterations, solver.type.c_str());

  // Plots for the substep last solved.
  const std::vector<float> residual = lab.residualByIteration();
  std::vector<float> logResidual(residual.size());
  std::transform(residual.begin(), residual.end(), logResidual.begin(),
                 [](float r) { return std::log10(std::max(r, 1e-12f)); });
  const float plotWidth = ImGui::GetContentRegionAvail().x / 3.0f - 6.0f;
  char residualTitle[128] = "max residual (log)";
  if (!residual.empty()) {
    std::snprintf(residualTitle, sizeof residualTitle, "max residual (log): %.3g .. %.3g", double(residual.front()),
                  double(residual.back()));
  }
  ImGui::PlotLines("##residual", logResidual.data(), int(logResidual.size()), 0, residualTitle, FLT_MAX, FLT_MAX,
                   ImVec2(plotWidth, 70.0f));
  ImGui::SameLine();
  int selectedRow = -1;
  for (int r = 0; r < lab.rowCount(); ++r) {
    if (lab.constraintOfRow(r) == state.selectedConstraint) {
      selectedRow = r;
      break;
    }
  }
  const std::vector<float> lambda = selectedRow >= 0 ? lab.lambdaByIteration(selectedRow) : std::vector<float>{};
  char lambdaTitle[160] = "select a row: its lambda";
  if (selectedRow >= 0) {
    std::snprintf(lambdaTitle, sizeof lambdaTitle, "lambda of %s: %.4g", lab.constraintName(selectedRow).c_str(),
                  lambda.empty() ? 0.0 : double(lambda.back()));
  }
  ImGui::PlotLines("##lambda", lambda.data(), int(lambda.size()), 0, lambdaTitle, FLT_MAX, FLT_MAX,
                   ImVec2(plotWidth, 70.0f));
  ImGui::SameLine();
  const std::vector<float> gap = selectedRow >= 0 ? lab.exactGapByIteration(selectedRow) : std::vector<float>{};
  char gapTitle[96] = "|lambda - exact| (log)";
  if (!gap.empty()) {
    std::snprintf(gapTitle, sizeof gapTitle, "|lambda - exact| (log): %.2g", std::pow(10.0, double(gap.back())));
  } else if (!lambda.empty()) {
    std::snprintf(gapTitle, sizeof gapTitle, "no exact lambda: K is singular");
  }
  ImGui::PlotLines("##exact", gap.data(), int(gap.size()), 0, gapTitle, FLT_MAX, FLT_MAX, ImVec2(plotWidth, 70.0f));

  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Resizable;
  const bool rowsReady = int(world.rows().size()) == lab.rowCount();
  const bool avbd = solver.type == "avbd";
  const int columns = avbd ? AvbdColumnCount : ColumnCount;
  if (rowsReady && ImGui::BeginTable("rows", columns, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    const char* headers[AvbdColumnCount] = {"constraint", "row", "C", "J v", "bias", "eff. mass", "delta lambda",
                                            "lambda", "lower", "upper", "clamped", "penalty", "force", "body |dq|"};
    for (int c = 0; c < columns; ++c) {
      ImGui::TableSetupColumn(headers[c], c == ConstraintColumn ? ImGuiTableColumnFlags_DefaultSort : 0);
    }
    ImGui::TableHeadersRow();
    std::vector<int> order(size_t(lab.rowCount()));
    std::iota(order.begin(), order.end(), 0);
    if (const ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount > 0) {
      const int column = specs->Specs[0].ColumnIndex;
      const bool ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const double x = sortValue(world, lab, a, column), y = sortValue(world, lab, b, column);
        return ascending ? x < y : x > y;
      });
    }
    ImGuiListClipper clipper;
    clipper.Begin(int(order.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const int row = order[size_t(i)];
        const Row<D>& r = world.rows()[size_t(row)];
        const RowIterationRecord* last = lab.latest(row);
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        const bool selected = lab.constraintOfRow(row) == state.selectedConstraint;
        ImGui::PushID(row);
        if (ImGui::Selectable(lab.constraintName(row).c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
          state.selectedConstraint = selected ? -1 : lab.constraintOfRow(row);
        }
        ImGui::PopID();
        ImGui::TableNextColumn();
        ImGui::Text("%d", lab.rowInConstraint(row));
        numberCell(r.C);
        numberCell(last ? last->jvBefore : 0.0);
        numberCell(r.bias);
        numberCell(r.effectiveMass);
        numberCell(last ? last->deltaLambda : 0.0);
        numberCell(r.lambda);
        numberCell(r.lower);
        numberCell(r.upper);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(last && last->clamped ? "yes" : "");
        if (avbd) {
          numberCell(last ? last->penalty : 0.0);
          numberCell(last ? last->force : 0.0);
          numberCell(last ? last->bodyUpdate : 0.0);
        }
      }
    }
    ImGui::EndTable();
  } else if (!rowsReady) {
    ImGui::TextDisabled("rows are built in the first step: press Step iteration");
  }
  ImGui::End();
}

template void drawSolverPanel<2>(const World<2>&, const SolverLab&, SolverPanelState&, PanelPlacement&);
template void drawSolverPanel<3>(const World<3>&, const SolverLab&, SolverPanelState&, PanelPlacement&);

}  // namespace tether::sandbox
