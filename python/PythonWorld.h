#pragma once
// A world as the Python module holds it: the scene it came from and the options laid
// over the scene file's settings (a snapshot is framed on, and a comparison reruns, that
// same scene), the world, and a solver lab attached to it so that rows() can show what
// the latest solver iteration did to every row.
//
// Nothing here is Python-specific but the tables it returns: the module (TetherModule)
// turns them into numpy arrays, releases the GIL around the stepping, and translates
// the errors.

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "physics/scene/Scene.h"
#include "python/ColumnTable.h"
#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/commands/SnapshotCommand.h"
#include "sandbox/panels/SolverLab.h"

namespace tether::python {

// The scene argument names no readable scene file and no built-in scene.
class SceneNotFound : public std::runtime_error {
 public:
  SceneNotFound(const std::string& message, std::string scene) : std::runtime_error(message), scene_(std::move(scene)) {}
  const std::string& scene() const { return scene_; }

 private:
  std::string scene_;
};

class PythonWorld {
 public:
  // scene: a scene file or a built-in scene's name. Throws SceneNotFound, SceneError
  // (what is wrong in the file) and CommandError (an option's value).
  PythonWorld(const std::string& scene, const sandbox::SimulationOptions& options);
  PythonWorld(const PythonWorld&) = delete;
  PythonWorld& operator=(const PythonWorld&) = delete;

  // --- stepping; each throws CommandError (exitDiverged) when a body's state becomes
  // non-finite at the end of a step -------------------------------------------------
  // n whole steps; the first finishes the step under way, if one is.
  void step(long n);
  void advanceIteration();
  void advanceSubstep();
  void advancePhase();
  // Steps like step(steps) and returns every line of the solver trace those steps made
  // (the columns of `run --trace`), only the given constraints' when any are given.
  ColumnTable trace(long steps, const std::vector<std::string>& constraints);

  // --- reading ------------------------------------------------------------------------
  // One line per row of the world's rows as last built, with the trace's columns, from
  // the latest solver iteration of that substep (see the module's rows() docstring).
  ColumnTable rows() const;
  // One line per body of the scene: name, position, orientation, linear_velocity,
  // angular_velocity (vectors D wide, a 3D orientation the quaternion w, x, y, z).
  ColumnTable bodies() const;
  // The text of `run --state-out`.
  std::string stateText() const;
  // Writes it to path, whole or not at all. Throws CommandError.
  void save(const std::string& path) const;
  // The frame `snapshot` draws of the world as it is now. Throws CommandError.
  sandbox::Snapshot snapshot(const sandbox::FrameLook& look) const;

  // Replaces the options laid over the scene file's settings (all of them: the old with
  // the new). Between steps they apply at once, inside a step from the next one.
  void setOptions(const sandbox::SimulationOptions& options);
  const sandbox::SimulationOptions& options() const { return options_; }
  const std::string& sceneArgument() const { return sceneArgument_; }
  const SceneInfo& info() const { return scene_->info; }

  int dimension() const { return scene_->info.dimension; }
  const SolverSettings& solverSettings() const;
  double dt() const;
  std::string phaseName() const;
  double time() const;
  long stepCount() const;
  int substep() const;
  int iterationsDone() const;
  bool atStepStart() const;
  long bodyCount() const;  // the scene's, not a controller's helpers
  long constraintCount() const;

 private:
  template <typename F>
  decltype(auto) visit(F&& f) {
    return std::visit(std::forward<F>(f), scene_->world);
  }
  template <typename F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), std::as_const(scene_->world));
  }

  std::string sceneArgument_;
  sandbox::SimulationOptions options_;
  std::unique_ptr<Scene> scene_;  // never moved: the lab keeps a reference to its world
  sandbox::SolverLab lab_;
};

}  // namespace tether::python
