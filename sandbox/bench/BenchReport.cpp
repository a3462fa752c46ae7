#include "sandbox/bench/BenchReport.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace tether::sandbox {

namespace {

// Numbers in full (round-trip) precision, so that a line can be checked against a run.
std::string full(double value) {
  if (std::isnan(value)) return "nan";
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string brief(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// A CSV field: quoted when it holds a comma or a quote.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

const BenchCase* findCase(const std::vector<BenchCase>& cases, const std::string& id) {
  for (const BenchCase& c : cases) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

bool measured(const BenchResult& r) { return r.status == "ok"; }

std::string unitOf(BenchMetric metric) { return metric == BenchMetric::EnergyDrift ? "" : " m"; }

}  // namespace

std::string runCommandFor(const BenchResult& r, const std::string& scenePath) {
  std::string command = "sandbox run " + scenePath + " --solver " + r.solver + " --iterations " +
                        std::to_string(r.effort.iterations) + " --substeps " + std::to_string(r.effort.substeps);
  if (r.effort.positionIterations > 0) command += " --position-iterations " + std::to_string(r.effort.positionIterations);
  return command;
}

void writeBenchCsv(std::ostream& out, const std::vector<BenchCase>& cases, const std::vector<BenchResult>& results) {
  out << "scene,title,metric,contender,engine,solver,effort,iterations,substeps,position_iterations,dt,steps,bodies,"
         "rows,status,blew_up_at_step,repeats,us_per_step,us_per_step_min,solver_us_per_step,velocity_us_per_step,"
         "ns_per_row_iteration,max_joint_error_end,rms_joint_error_end,max_joint_error_run,equilibrium_error,"
         "energy_drift_end,energy_drift,note\n";
  for (const BenchResult& r : results) {
    const BenchCase* c = findCase(cases, r.caseId);
    out << field(r.caseId) << ',' << field(c ? c->title : "") << ',' << (c ? metricName(c->metric) : "") << ','
        << field(r.contender) << ',' << field(r.engine) << ',' << field(r.solver) << ',' << field(r.effortLabel) << ','
        << r.effort.iterations << ',' << r.effort.substeps << ',' << r.effort.positionIterations << ',' << full(r.dt)
        << ',' << r.steps << ',' << r.bodies << ',' << r.rows << ',' << r.status << ',' << r.blewUpAtStep << ','
        << r.repeats << ',' << full(r.usPerStep) << ',' << full(r.usPerStepMin) << ',' << full(r.solverUsPerStep) << ','
        << full(r.velocityUsPerStep) << ',' << full(r.nsPerRowIteration) << ',' << full(r.maxJointErrorEnd) << ','
        << full(r.rmsJointErrorEnd) << ',' << full(r.maxJointErrorRun) << ','
        << (r.equilibriumError < 0.0 ? std::string("") : full(r.equilibriumError)) << ',' << full(r.energyDriftEnd)
        << ',' << full(r.energyDriftMax) << ',' << field(r.note) << '\n';
  }
}

void writeScalingCsv(std::ostream& out, const std::vector<ScalingResult>& results) {
  out << "contender,engine,effort,links,steps,us_per_step,status,note\n";
  for (const ScalingResult& r : results) {
    out << field(r.contender) << ',' << field(r.engine) << ',' << field(r.effortLabel) << ',' << r.links << ','
        << r.steps << ',' << full(r.usPerStep) << ',' << r.status << ',' << field(r.note) << '\n';
  }
}

double fittedExponent(const std::vector<ScalingResult>& results, const std::string& contender) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const ScalingResult& r : results) {
    if (r.contender != contender || r.status != "ok" || !(r.usPerStep > 0.0)) continue;
    const double x = std::log(double(r.links)), y = std::log(r.usPerStep);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double denominator = n * sxx - sx * sx;
  return n >= 2 && denominator > 0.0 ? (n * sxy - sx * sy) / denominator : std::numeric_limits<double>::quiet_NaN();
}

void writeSummary(std::ostream& out, const BenchMachine& machine, const std::vector<BenchCase>& cases,
                  const std::vector<BenchResult>& results, const std::vector<ScalingResult>& scaling) {
  out << "# Tether bench: speed against error\n\n"
      << "- Command: `" << machine.command << "` (" << machine.date << ")\n"
      << "- Machine: " << machine.cpu << "; " << machine.pinnedTo << "; one thread\n"
      << "- Build: " << machine.buildType << ", " << machine.compiler << "\n";
  for (const std::string& peer : machine.peers) out << "- Peer: " << peer << "\n";
  out << "\nTime per step is the median of repeated runs of the whole scene (each from its start). Errors are\n"
         "measured by the same code for every engine, on a Tether copy of its state after every step.\n"
         "For each contender, the cheapest configuration that reaches each error, its time per step, and\n"
         "that time over Box2D 8+3's on the same scene; `-` where no configuration reached it.\n";
  const double thresholds[] = {1e-2, 1e-3, 1e-6};
  for (const BenchCase& c : cases) {
    std::vector<const BenchResult*> mine;
    for (const BenchResult& r : results) {
      if (r.caseId == c.id) mine.push_back(&r);
    }
    if (mine.empty()) continue;
    const BenchResult* box2d = nullptr;
    for (const BenchResult* r : mine) {
      if (r->contender == "box2d" && r->effort.iterations == 8 && r->effort.positionIterations == 3 &&
          r->effort.substeps == 1 && measured(*r)) {
        box2d = r;
      }
    }
    const std::string unit = unitOf(c.metric);
    out << "\n## " << c.title << " (" << c.reference << ")\n\n"
        << "Ranked by " << metricName(c.metric) << ". ";
    if (box2d) {
      out << "Box2D 8+3: " << brief(box2d->usPerStep) << " us per step, " << brief(rankedError(c, *box2d)) << unit
          << ".\n\n";
    } else {
      out << "Box2D 8+3 did not run here.\n\n";
    }
    out << "| contender | to 1e-2" << unit << " | to 1e-3" << unit << " | to 1e-6" << unit << " | lowest reached |\n"
        << "|---|---|---|---|---|\n";
    std::vector<std::string> order;
    for (const BenchResult* r : mine) {
      if (order.empty() || order.back() != r->contender) order.push_back(r->contender);
    }
    for (const std::string& contender : order) {
      std::vector<const BenchResult*> runs;
      std::string why;
      int blown = 0, overBudget = 0;
      for (const BenchResult* r : mine) {
        if (r->contender != contender) continue;
        if (measured(*r)) runs.push_back(r);
        else if (r->status == "blew_up") ++blown;
        else if (r->status == "over_budget") ++overBudget;
        else why = r->note;
      }
      out << "| " << contender;
      if (runs.empty()) {
        out << " | - | - | - | " << (why.empty() ? (blown ? "blew up at every effort run" : "over the work budget") : why)
            << " |\n";
        continue;
      }
      for (double threshold : thresholds) {
        const BenchResult* cheapest = nullptr;
        for (const BenchResult* r : runs) {
          if (rankedError(c, *r) <= threshold && (!cheapest || r->usPerStep < cheapest->usPerStep)) cheapest = r;
        }
        out << " | ";
        if (!cheapest) {
          out << "-";
          continue;
        }
        out << cheapest->effortLabel << ": " << brief(cheapest->usPerStep) << " us";
        if (box2d) out << " (" << brief(cheapest->usPerStep / box2d->usPerStep) << "x)";
      }
      const BenchResult* best = runs.front();
      for (const BenchResult* r : runs) {
        const double e = rankedError(c, *r), b = rankedError(c, *best);
        if (e < b || (e == b && r->usPerStep < best->usPerStep)) best = r;
      }
      out << " | " << brief(rankedError(c, *best)) << unit << " at " << best->effortLabel << " (" << brief(best->usPerStep)
          << " us)";
      if (blown) out << "; blew up at " << blown << " effort" << (blown > 1 ? "s" : "");
      if (overBudget) out << "; " << overBudget << " over budget";
      out << " |\n";
    }
  }
  if (!scaling.empty()) {
    std::map<int, bool> sizes;
    for (const ScalingResult& r : scaling) sizes[r.links] = true;
    out << "\n## Cost against size\n\nA chain of N pinned links (as P2), time per step in us at each contender's "
           "everyday effort, and the fitted exponent of time ~ N^k.\n\n| contender | effort |";
    for (const auto& [links, unused] : sizes) out << ' ' << links << " |";
    out << " k |\n|---|---|";
    for (size_t i = 0; i <= sizes.size(); ++i) out << "---|";
    out << '\n';
    std::vector<std::string> order;
    for (const ScalingResult& r : scaling) {
      if (order.empty() || order.back() != r.contender) order.push_back(r.contender);
    }
    for (const std::string& contender : order) {
      std::string effort;
      std::map<int, std::string> cells;
      for (const ScalingResult& r : scaling) {
        if (r.contender != contender) continue;
        effort = r.effortLabel;
        cells[r.links] = r.status == "ok" ? brief(r.usPerStep) : r.status;
      }
      out << "| " << contender << " | " << effort << " |";
      for (const auto& [links, unused] : sizes) out << ' ' << (cells.count(links) ? cells[links] : "-") << " |";
      const double k = fittedExponent(scaling, contender);
      out << ' ' << (std::isnan(k) ? std::string("-") : brief(k)) << " |\n";
    }
  }
}

}  // namespace tether::sandbox
