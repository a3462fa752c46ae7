#include "python/PythonWorld.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/output/StateWriter.h"
#include "sandbox/output/TraceLines.h"

namespace tether::python {

using sandbox::CommandError;

namespace {

template <typename W>
struct WorldDimension;
template <int D>
struct WorldDimension<World<D>> {
  static constexpr int value = D;
};

// A line of the trace as a line of the table, column for column.
void appendTraceLine(ColumnTable& table, const sandbox::TraceLine& line) {
  table.beginLine();
  sandbox::forEachTraceField(line, [&](std::string_view name, const auto& value) { table.append(name, value); });
}

// The trace of a run, as a table: a line of columns per row per iteration.
template <int D>
class TraceTable final : public sandbox::TraceLineSink<D> {
 public:
  using sandbox::TraceLineSink<D>::TraceLineSink;
  ColumnTable table;

 private:
  void writeLine(const sandbox::TraceLine& line) override { appendTraceLine(table, line); }
};

// A world has one trace sink: this one hands each record to two.
class BothSinks final : public TraceSink {
 public:
  BothSinks(TraceSink& first, TraceSink& second) : first_(first), second_(second) {}
  void record(const TracePoint& where, const RowIterationRecord& row) override {
    first_.record(where, row);
    second_.record(where, row);
  }
  void constraintBroke(const TracePoint& where, int constraintIndex) override {
    first_.constraintBroke(where, constraintIndex);
    second_.constraintBroke(where, constraintIndex);
  }

 private:
  TraceSink& first_;
  TraceSink& second_;
};

// Puts the lab back as the world's sink however the block is left (a diverged step
// throws).
template <int D>
class LabRestored {
 public:
  LabRestored(World<D>& world, sandbox::SolverLab& lab) : world_(world), lab_(lab) {}
  ~LabRestored() { world_.setTraceSink(&lab_); }
  LabRestored(const LabRestored&) = delete;
  LabRestored& operator=(const LabRestored&) = delete;

 private:
  World<D>& world_;
  sandbox::SolverLab& lab_;
};

// A table of the trace's columns with no lines.
ColumnTable emptyTraceTable() {
  ColumnTable table;
  const TracePoint where;
  const std::string name;
  const RowIterationRecord record;
  appendTraceLine(table, sandbox::TraceLine{where, name, 0, record});
  table.dropLines();
  return table;
}

}  // namespace

PythonWorld::PythonWorld(const std::string& scene, const sandbox::SimulationOptions& options)
    : sceneArgument_(scene), options_(options) {
  try {
    scene_ = std::make_unique<Scene>(sandbox::loadSceneFile(scene));
  } catch (const CommandError& e) {
    throw SceneNotFound(e.what(), scene);
  }
  sandbox::applySimulationOptions(*scene_, options_);
  visit([&](auto& world) { lab_.attach(world); });
}

void PythonWorld::step(long n) {
  visit([&](auto& world) {
    long remaining = n;
    if (remaining > 0 && !world.atStepStart()) {  // the step under way, recorded from its start
      sandbox::stepChecked(world);
      --remaining;
    }
    // The steps before the last run without the lab: the trace's exact solve costs a
    // direct solve per substep, and rows() shows only the last step. A sink changes
    // nothing in the motion (tested bit for bit).
    if (remaining > 1) {
      LabRestored restored(world, lab_);
      world.setTraceSink(nullptr);
      for (long i = 0; i + 1 < remaining; ++i) sandbox::stepChecked(world);
    }
    if (remaining > 0) sandbox::stepChecked(world);
  });
}

namespace {

// Inside a step as after one: a body's state that is no longer finite is a divergence
// (tether.DivergedError), as stepChecked says of whole steps.
template <int D>
void checkFinite(const World<D>& world) {
  if (!world.isFinite()) {
    throw CommandError("the simulation diverged inside step " + std::to_string(world.stepCount() + 1) +
                           ": a body's state is not finite",
                       sandbox::exitDiverged);
  }
}

}  // namespace

void PythonWorld::advanceIteration() {
  visit([](auto& world) {
    world.advanceIteration();
    checkFinite(world);
  });
}
void PythonWorld::advanceSubstep() {
  visit([](auto& world) {
    world.advanceSubstep();
    checkFinite(world);
  });
}
void PythonWorld::advancePhase() {
  visit([](auto& world) {
    world.advancePhase();
    checkFinite(world);
  });
}

ColumnTable PythonWorld::trace(long steps, const std::vector<std::string>& constraints) {
  return visit([&](auto& world) {
    constexpr int D = WorldDimension<std::decay_t<decltype(world)>>::value;
    sandbox::TraceFilter filter;
    filter.constraints = constraints;
    TraceTable<D> trace(world, filter);
    // Lines in memory, 18 columns each: a guard against gigabytes by accident, as the
    // command line's against a file too large.
    constexpr double maxLines = 5e6;
    const SolverSettings& s = world.settings().solver;
    const double lines = double(steps) * s.substeps * (s.iterations + world.solver().relaxIterations(s)) *
                         double(trace.rowsPerIteration());
    if (lines > maxLines) {
      throw CommandError("steps: this trace would hold " + std::to_string(long(lines)) + " lines, more than the " +
                             std::to_string(long(maxLines)) + " it may; trace fewer steps or name constraints=",
                         sandbox::exitUsage);
    }
    BothSinks both(lab_, trace);
    {
      LabRestored restored(world, lab_);
      world.setTraceSink(&both);
      for (long i = 0; i < steps; ++i) sandbox::stepChecked(world);
    }
    if (trace.table.lineCount() == 0) return emptyTraceTable();
    return std::move(trace.table);
  });
}

ColumnTable PythonWorld::rows() const {
  return visit([&](const auto& world) {
    const auto rows = world.rows();
    // Which step and substep the rows were built in. A substep's rows are built in its
    // build_rows phase: until then rows() holds the previous substep's. Just before the
    // first substep's build_rows the step's contacts are already found but its rows not
    // yet built: there are none to show.
    long step = world.stepCount() + 1;
    int substep = world.substep();
    if (world.atStepStart()) {
      step = world.stepCount();
      substep = lab_.where().step == step ? lab_.where().substep : world.settings().solver.substeps - 1;
    } else if (world.phase() == StepPhase::IntegrateVelocities || world.phase() == StepPhase::BuildRows) {
      if (world.substep() == 0) return emptyTraceTable();
      substep = world.substep() - 1;
    }
    // The lab's records are of that substep when it made them there.
    const bool recorded =
        lab_.where().step == step && lab_.where().substep == substep && size_t(lab_.rowCount()) == rows.size();
    ColumnTable table;
    for (size_t r = 0; r < rows.size(); ++r) {
      int rowInConstraint = 0;
      const std::string& name = world.constraintOfRow(int(r), &rowInConstraint).name();
      const RowIterationRecord* latest = recorded ? lab_.latest(int(r)) : nullptr;
      if (latest) {
        appendTraceLine(table, sandbox::TraceLine{lab_.where(), name, rowInConstraint, *latest});
      } else {
        // No iteration of this substep has reached the row yet: what its build gave it.
        constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
        const auto& row = rows[r];
        RowIterationRecord built;
        built.row = int(r);
        built.C = row.C;
        built.jvBefore = built.deltaLambda = built.jvAfter = unknown;
        built.bias = row.bias;
        built.effectiveMass = row.effectiveMass;
        built.lambda = row.lambda;
        built.lower = row.lower;
        built.upper = row.upper;
        const TracePoint where{step, substep, 0, ""};
        appendTraceLine(table, sandbox::TraceLine{where, name, rowInConstraint, built});
      }
    }
    if (rows.empty()) return emptyTraceTable();
    return table;
  });
}

namespace {

void appendRotation(ColumnTable& table, double angle) { table.append("orientation", angle); }
void appendRotation(ColumnTable& table, const Eigen::Quaterniond& q) {
  const double wxyz[] = {q.w(), q.x(), q.y(), q.z()};
  table.appendVector("orientation", wxyz);
}
void appendAngular(ColumnTable& table, double w) { table.append("angular_velocity", w); }
void appendAngular(ColumnTable& table, const Eigen::Vector3d& w) {
  table.appendVector("angular_velocity", std::span<const double>(w.data(), 3));
}

}  // namespace

ColumnTable PythonWorld::bodies() const {
  return visit([&](const auto& world) {
    constexpr int D = WorldDimension<std::decay_t<decltype(world)>>::value;
    ColumnTable table;
    for (const auto& body : world.bodies()) {
      if (body.helper) continue;  // a controller's, not the scene's (as in the state file)
      table.beginLine();
      table.append("name", std::string_view(body.name));
      table.appendVector("position", std::span<const double>(body.position.data(), D));
      appendRotation(table, body.rotation);
      table.appendVector("linear_velocity", std::span<const double>(body.linearVelocity.data(), D));
      appendAngular(table, body.angularVelocity);
    }
    return table;
  });
}

std::string PythonWorld::stateText() const {
  std::ostringstream text;
  visit([&](const auto& world) { sandbox::writeState(text, scene_->info, world); });
  return text.str();
}

void PythonWorld::save(const std::string& path) const {
  sandbox::OutputFile out(path, "state");
  out.stream() << stateText();
  out.commit();
}

sandbox::Snapshot PythonWorld::snapshot(const sandbox::FrameLook& look) const {
  return visit([&](const auto& world) {
    sandbox::FrameSettings settings = sandbox::checkedFrameSettings(look, 1280, 720);
    settings.draw.sceneName = scene_->info.name;
    settings.draw.highlightConstraint = sandbox::highlightedConstraint(settings, world);
    sandbox::Snapshot snapshot = sandbox::renderWorld(world, lab_, settings, sceneArgument_, options_, scene_->info);
    snapshot.iteration = world.atStepStart() ? 0 : world.iterationsDone();
    return snapshot;
  });
}

void PythonWorld::setOptions(const sandbox::SimulationOptions& options) {
  sandbox::applySimulationOptions(*scene_, options);
  options_ = options;
}

const SolverSettings& PythonWorld::solverSettings() const {
  return visit([](const auto& world) -> const SolverSettings& { return world.settings().solver; });
}
double PythonWorld::dt() const {
  return visit([](const auto& world) { return world.settings().dt; });
}
std::string PythonWorld::phaseName() const {
  return visit([](const auto& world) { return std::string(stepPhaseName(world.phase())); });
}
double PythonWorld::time() const {
  return visit([](const auto& world) { return world.time(); });
}
long PythonWorld::stepCount() const {
  return visit([](const auto& world) { return world.stepCount(); });
}
int PythonWorld::substep() const {
  return visit([](const auto& world) { return world.substep(); });
}
int PythonWorld::iterationsDone() const {
  return visit([](const auto& world) {
    // The world counts a substep's iterations from its warm start on; before that, the
    // count left is the previous substep's.
    const StepPhase phase = world.phase();
    const bool beforeTheSolve =
        phase == StepPhase::FindContacts || phase == StepPhase::IntegrateVelocities || phase == StepPhase::BuildRows ||
        phase == StepPhase::WarmStart;
    return beforeTheSolve ? 0 : world.iterationsDone();
  });
}
bool PythonWorld::atStepStart() const {
  return visit([](const auto& world) { return world.atStepStart(); });
}
long PythonWorld::bodyCount() const {
  return visit([](const auto& world) {
    long count = 0;
    for (const auto& body : world.bodies()) count += body.helper ? 0 : 1;
    return count;
  });
}
long PythonWorld::constraintCount() const {
  return visit([](const auto& world) { return long(world.constraints().size()); });
}

}  // namespace tether::python
