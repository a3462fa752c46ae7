// The Python module `tether`: the sandbox's worlds, stepped and read from Python.
// pybind11 bindings only; the work is done by PythonWorld and the sandbox's own
// functions (scene loading, the state writer, the trace's lines, the off-screen frames,
// the solver comparison), so Python sees exactly what the command line writes.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "physics/scene/SceneError.h"
#include "physics/solvers/SolverFactory.h"
#include "python/ColumnTable.h"
#include "python/LoadOptions.h"
#include "python/PythonWorld.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/commands/SolverComparison.h"
#include "sandbox/output/TraceLines.h"

namespace py = pybind11;
using tether::python::ColumnTable;
using tether::python::PythonWorld;
using tether::sandbox::CommandError;
using tether::sandbox::SimulationOptions;

namespace {

// The module's exception types (owned by the module; kept for the translator).
PyObject* sceneErrorType = nullptr;
PyObject* divergedErrorType = nullptr;

// Sets the Python error: a SceneError with its file and field.
void setSceneError(const std::string& message, const std::string& file, const std::optional<std::string>& field) {
  py::object error = py::reinterpret_borrow<py::object>(sceneErrorType)(message);
  error.attr("file") = file;
  error.attr("field") = field ? py::object(py::str(*field)) : py::object(py::none());
  PyErr_SetObject(sceneErrorType, error.ptr());
}

// SceneError and SceneNotFound: tether.SceneError; a diverged step: tether.DivergedError;
// any other CommandError (an option's value): ValueError, the option named as in Python.
void translateErrors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const tether::SceneError& e) {
    setSceneError(e.what(), e.file(), e.field().empty() ? std::nullopt : std::optional(e.field()));
  } catch (const tether::python::SceneNotFound& e) {
    setSceneError(e.what(), e.scene(), std::nullopt);
  } catch (const CommandError& e) {
    if (e.exitStatus() == tether::sandbox::exitDiverged) {
      PyErr_SetString(divergedErrorType, e.what());
    } else {
      PyErr_SetString(PyExc_ValueError, tether::python::pythonMessage(e.what()).c_str());
    }
  }
}

std::string pathText(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

// None: a DataFrame when pandas is installed; True: a DataFrame; False: a dict of arrays.
std::optional<bool> frameChoice(const py::object& asFrame) {
  if (asFrame.is_none()) return std::nullopt;
  if (!py::isinstance<py::bool_>(asFrame)) throw py::type_error("as_frame: expected None, True or False");
  return asFrame.cast<bool>();
}

std::vector<std::string> solverList(const py::object& solvers) {
  if (py::isinstance<py::str>(solvers)) {
    const std::string text = solvers.cast<std::string>();
    return text == "all" ? tether::availableSolvers() : tether::sandbox::parseNameList(text, "--compare");
  }
  try {
    return solvers.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw py::type_error("solvers: expected 'all', a str of names separated by commas, or a list of str");
  }
}

std::vector<std::string> constraintList(const py::object& constraints) {
  if (constraints.is_none()) return {};
  if (py::isinstance<py::str>(constraints)) return {constraints.cast<std::string>()};
  try {
    return constraints.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw py::type_error("constraints: expected None, a constraint's name or a list of names");
  }
}

py::object comparison(const std::string& scene, const SimulationOptions& options, const py::object& solvers,
                      const py::object& asFrame) {
  const std::vector<std::string> names = solverList(solvers);
  const std::optional<bool> frame = frameChoice(asFrame);
  std::vector<tether::sandbox::SolverRunSummary> summaries;
  {
    py::gil_scoped_release release;
    summaries = tether::sandbox::compareSolvers(scene, options, names);
  }
  ColumnTable table;
  for (const auto& s : summaries) {
    table.beginLine();
    table.append("solver", std::string_view(s.solver));
    table.append("diverged", s.diverged);
    table.append("diverged_at_step", s.divergedAtStep);
    table.append("max_error", s.maxError);
    table.append("final_rms_error", s.finalRmsError);
    table.append("energy_change", s.energyChange);
    table.append("microseconds_per_step", s.microsecondsPerStep);
  }
  return table.toFrameOrArrays(frame);
}

py::dict settingsDict(const PythonWorld& world) {
  const tether::SolverSettings& s = world.solverSettings();
  py::dict settings;
  settings["solver"] = s.type;
  settings["dt"] = world.dt();
  settings["iterations"] = s.iterations;
  settings["substeps"] = s.substeps;
  settings["beta"] = s.beta;
  settings["warm_start"] = s.warmStart;
  settings["stabilisation"] = nameOf(s.stabilisation);
  settings["position_iterations"] = s.positionIterations;
  settings["accumulate"] = s.accumulate;
  settings["project_positions"] = s.projectPositions;
  settings["order"] = nameOf(s.order);
  settings["seed"] = s.seed;
  settings["relaxation"] = s.relaxation;
  settings["hertz"] = s.hertz;
  settings["damping_ratio"] = s.dampingRatio;
  settings["compliance"] = s.compliance;
  settings["avbd_alpha"] = s.avbdAlpha;
  settings["avbd_beta"] = s.avbdBeta;
  settings["avbd_gamma"] = s.avbdGamma;
  return settings;
}

std::string describe(const PythonWorld& world) {
  const tether::SolverSettings& s = world.solverSettings();
  std::string where = "step " + std::to_string(world.stepCount());
  if (!world.atStepStart()) {
    where = "inside step " + std::to_string(world.stepCount() + 1) + " (substep " + std::to_string(world.substep()) +
            ", " + std::to_string(world.iterationsDone()) + " iterations done)";
  }
  auto count = [](size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  return "<tether.World '" + world.info().name + "' " + std::to_string(world.dimension()) + "D, " +
         count(size_t(world.bodyCount()), "body", "bodies") + ", " +
         count(size_t(world.constraintCount()), "constraint", "constraints") + "; " + where + ", t = " +
         std::string(py::repr(py::float_(world.time()))) + " s, next phase " + world.phaseName() + "; " + s.type + " x" +
         count(size_t(s.iterations), "iteration", "iterations") + ", " + count(size_t(s.substeps), "substep", "substeps") + ">";
}

py::array rgbArray(const tether::render::Image& image) {
  py::array_t<std::uint8_t> rgb({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)});
  std::uint8_t* out = rgb.mutable_data();
  for (size_t pixel = 0; pixel < size_t(image.width) * size_t(image.height); ++pixel) {
    for (size_t channel = 0; channel < 3; ++channel) out[pixel * 3 + channel] = image.rgba[pixel * 4 + channel];
  }
  return rgb;
}

// --- docstrings -------------------------------------------------------------------------

constexpr const char* moduleDoc = R"(Tether from Python: load a scene, step the solver (whole steps, substeps, phases or
one solver iteration at a time), read every row and body as numpy arrays, render
frames, compare solvers. The same code and files as the `sandbox` program.

    import tether
    world = tether.load("seed_rope_bridge", iterations=20)
    world.advance_iteration()          # inside step 1, after its first iteration
    rows = world.rows()                # C, J v, bias, effective mass, lambda, ... per row
    world.step(600)
    world.save("state.json")           # the file `sandbox run --state-out` writes

tether.scenes() lists the built-in scenes. Scene errors raise tether.SceneError (a
ValueError) with the command line's message; a step that leaves a body's state
non-finite raises tether.DivergedError.)";

constexpr const char* loadDoc = R"(load(scene_or_path, **settings) -> World

Loads a scene file, or a built-in scene by name (tether.scenes()), with settings that
override the scene file's, as `sandbox run`'s options do (the same names with _ for -):

    solver               'gauss-seidel', 'jacobi', 'soft-step', 'xpbd',
                         'position-projection', 'direct' or 'tutorial'
    dt                   time step, s
    iterations           solver iterations per substep
    substeps             substeps per step
    beta                 Baumgarte factor, 0 to 1
    warm_start           True or False
    stabilisation        'auto' (Baumgarte; Jacobi: split), 'baumgarte', 'none', 'position' or 'split'
    position_iterations  position projection's iterations
    accumulate           clamp the accumulated impulse (True) or each increment
    project_positions    direct: Newton steps onto C(x) = 0 after the positions move
    order                Gauss-Seidel's and soft step's sweep order: 'forward', 'reverse', 'shuffled' or 'colour'
    seed                 the shuffled order's seed
    relaxation           Jacobi's omega, 0 to 2
    hertz, damping_ratio soft step's stiffness (Hz) and damping ratio
    compliance           XPBD's compliance, m/N
    avbd_alpha, avbd_beta, avbd_gamma  AVBD's error kept per substep (0 to 1), penalty
                         ramp (N/m per m of error) and warm start decay (0 to 1)

Raises tether.SceneError (naming the file and the field) for a scene that does not load,
ValueError for a setting out of range, TypeError for an unknown setting.)";

constexpr const char* rowsDoc = R"(rows(as_frame=None) -> pandas.DataFrame or dict of numpy arrays

Every row of the solve as the latest solver iteration left it: one line per row (a
rod has 1 row, a ball-and-socket D), in the world's row order, with the columns of
`sandbox run --trace` (the same names and values as the trace's line of that iteration):

    step, substep, iteration  where: the step (from 1), substep (from 0) and iteration
                              (from 1) the values are from; iteration 0 when no
                              iteration of that substep has reached the row yet (then
                              only C, bias, effective_mass, lambda, lower and upper are
                              known and the rest is NaN, phase '')
    constraint, row           the constraint's name and the row within it
    C                         position error (m; rad for an angular row)
    jv_before                 J v as the row saw it (m/s; rad/s)
    bias                      velocity target b, e.g. beta C / h (m/s; rad/s)
    effective_mass            1 / (J M^-1 J^T) (kg; kg m^2)
    delta_lambda              the impulse this iteration added (N s; N m s)
    lambda, lower, upper      the accumulated impulse after it and its bounds (N s; N m s)
    clamped                   whether the bounds changed it (bool)
    jv_after                  J v right after the row's update (m/s; rad/s)
    phase                     'velocity' iterations, split impulse's 'split' ones, or soft step's 'relax' ones
    residual                  |J v + b + gamma lambda| after the whole sweep (m/s; rad/s; relax: |J v - rate|)
    exact_lambda              the direct solution of the same rows at the start of the
                              solve (N s; NaN where K is singular)
    penalty, force            AVBD's penalty k on the row (N/m) and its force f (N; its
                              lambda is -h f); NaN under the other solvers
    body_update               AVBD: the larger |dq| of the row's two bodies' block solves
                              in the iteration; NaN under the other solvers

The rows are those last built: a substep builds its rows in its 'build_rows' phase, so
until then they are the previous substep's (between steps, the last step's). Just before
a step's first 'build_rows' there are none (zero lines).
as_frame: None gives a DataFrame when pandas is installed, else a dict of 1-D arrays;
True or False asks for one of them.)";

constexpr const char* bodiesDoc = R"(bodies() -> dict of numpy arrays

The scene's bodies in scene order (N of them, D = 2 or 3), as the state file has them:

    name              (N,) str
    position          (N, D) m, of the centre of mass
    orientation       (N,) rad in 2D; (N, 4) unit quaternion w, x, y, z in 3D
    linear_velocity   (N, D) m/s
    angular_velocity  (N,) rad/s in 2D; (N, 3) rad/s in 3D (world frame)

Copies: stepping the world does not change them.)";

constexpr const char* traceDoc = R"(trace(steps=1, constraints=None, as_frame=None) -> DataFrame or dict of arrays

Takes `steps` whole steps (the first finishes the step under way, if any) and returns
the solver trace they made: one line per row per solver iteration, the columns of rows()
and of `sandbox run --trace` (the same values). constraints: a name or a list of names
to keep only theirs.)";

constexpr const char* snapshotDoc = R"(snapshot(size=(1280, 720), overlay=False, colour_by='error', labels='none', highlight=None) -> numpy array

The frame `sandbox snapshot` renders of the world as it is now (between steps or inside
one), off-screen: an array of shape (height, width, 3), dtype uint8, RGB, rows from the
top. Framed on the whole run of the scene, like every picture of it.

    overlay     False, True (scene name, time, solver settings, max |C|), or 'solver'
                (with the solver panel of the current substep)
    colour_by   'type', 'error' (|C|) or 'lambda' (|lambda|)
    labels      'none', 'bodies', 'constraints' or 'all'
    highlight   a constraint's name: drawn highlighted, with its force)";

constexpr const char* compareDoc = R"(compare(scene_or_path, solvers='all', **settings) -> DataFrame or dict of arrays

`sandbox run SCENE --compare SOLVERS`: the scene from its start under each solver, with
otherwise equal settings (those of load(), plus steps or time, s: how long; default the
scene's duration, else 10 s). One line per solver:

    solver                 its name
    diverged               whether a body's state became non-finite
    diverged_at_step       the step it did (0 when it did not)
    max_error              largest |C| over the run (m)
    final_rms_error        rms |C| at the end (m)
    energy_change          E_end - E_0 (J)
    microseconds_per_step  wall time per step, the error measure excluded

solvers: 'all', 'a,b' or a list of names. as_frame as in World.rows().)";

}  // namespace

PYBIND11_MODULE(tether, m) {
  m.doc() = moduleDoc;
  m.attr("__version__") = TETHER_VERSION;

  sceneErrorType = PyErr_NewExceptionWithDoc(
      "tether.SceneError",
      "A scene that does not load: str(error) is the command line's message, naming the file and the field. "
      "Attributes: file (the file, or the scene argument) and field (e.g. 'bodies[3].mass', or None).",
      PyExc_ValueError, nullptr);
  divergedErrorType = PyErr_NewExceptionWithDoc(
      "tether.DivergedError", "A step left a body's position or velocity non-finite (the command line's exit status 3).",
      PyExc_RuntimeError, nullptr);
  m.add_object("SceneError", py::handle(sceneErrorType));
  m.add_object("DivergedError", py::handle(divergedErrorType));
  py::register_exception_translator(translateErrors);

  m.def("scenes", &tether::sandbox::builtinSceneIds, "scenes() -> list of str\n\nThe built-in scenes' names, sorted.");
  m.def("solvers", &tether::availableSolvers, "solvers() -> list of str\n\nThe solvers' names.");

  m.def(
      "load",
      [](const py::object& scene, const py::kwargs& settings) {
        SimulationOptions options;
        tether::python::readSettings(settings, options, false, "load");
        return std::make_unique<PythonWorld>(pathText(scene), options);
      },
      py::arg("scene_or_path"), loadDoc);

  m.def(
      "compare",
      [](const py::object& scene, const py::object& solvers, const py::object& asFrame, const py::kwargs& settings) {
        SimulationOptions options;
        tether::python::readSettings(settings, options, true, "compare");
        const std::string path = pathText(scene);
        [[maybe_unused]] const PythonWorld loaded(path, options);  // SceneError, bad settings: before any run
        return comparison(path, options, solvers, asFrame);
      },
      py::arg("scene_or_path"), py::arg("solvers") = "all", py::kw_only(), py::arg("as_frame") = py::none(),
      compareDoc);

  py::class_<PythonWorld>(m, "World",
                          "A scene's world, made by tether.load(): step it, stop inside a step, read its rows and "
                          "bodies, render it. Use a world from one thread at a time.")
      .def(
          "step",
          [](PythonWorld& world, long n) {
            if (n < 0) throw py::value_error("n: expected a number of steps >= 0, got " + std::to_string(n));
            py::gil_scoped_release release;
            world.step(n);
          },
          py::arg("n") = 1,
          "step(n=1)\n\nTakes n whole steps of dt; the first finishes the step under way, if one is. Raises "
          "tether.DivergedError if a body's state becomes non-finite.")
      .def("advance_iteration", &PythonWorld::advanceIteration, py::call_guard<py::gil_scoped_release>(),
           "advance_iteration()\n\nRuns the step's phases up to and including the next solver iteration (a relax "
           "or position iteration counts as one too); in a substep without iterations, to its end.")
      .def("advance_substep", &PythonWorld::advanceSubstep, py::call_guard<py::gil_scoped_release>(),
           "advance_substep()\n\nRuns the phases to the end of the current substep.")
      .def("advance_phase", &PythonWorld::advancePhase, py::call_guard<py::gil_scoped_release>(),
           "advance_phase()\n\nRuns one phase of the step (one iteration for 'solve'): the one `phase` names.")
      .def_property_readonly("phase", &PythonWorld::phaseName,
                             "The phase advance_phase() runs next: 'integrate_velocities', 'build_rows', "
                             "'warm_start', 'solve', 'integrate_positions', 'relax', 'project_positions' or "
                             "'store_impulses'. Between steps, 'integrate_velocities'.")
      .def_property_readonly("time", &PythonWorld::time, "Simulated time of the whole steps done, s.")
      .def_property_readonly("step_count", &PythonWorld::stepCount, "Whole steps done.")
      .def_property_readonly("substep", &PythonWorld::substep, "The substep under way, from 0.")
      .def_property_readonly("iteration", &PythonWorld::iterationsDone,
                             "Solver iterations done in the substep under way.")
      .def_property_readonly("dimension", &PythonWorld::dimension, "2 or 3.")
      .def_property_readonly("name", [](const PythonWorld& w) { return w.info().name; }, "The scene's name.")
      .def_property_readonly("scene", &PythonWorld::sceneArgument, "The scene argument it was loaded from.")
      .def_property_readonly("settings", &settingsDict,
                             "The settings the world steps with, under load()'s keyword names (a change made "
                             "inside a step shows from the next).")
      .def(
          "update_settings",
          [](PythonWorld& world, const py::kwargs& settings) {
            SimulationOptions options = world.options();
            tether::python::readSettings(settings, options, false, "update_settings");
            world.setOptions(options);
          },
          "update_settings(**settings)\n\nChanges settings (load()'s keywords): between steps at once, inside a "
          "step from the next one.")
      .def(
          "rows", [](const PythonWorld& world, const py::object& asFrame) {
            return world.rows().toFrameOrArrays(frameChoice(asFrame));
          },
          py::kw_only(), py::arg("as_frame") = py::none(), rowsDoc)
      .def(
          "bodies", [](const PythonWorld& world) { return world.bodies().toArrays(); }, bodiesDoc)
      .def(
          "state",
          [](const PythonWorld& world) { return py::module_::import("json").attr("loads")(world.stateText()); },
          "state() -> dict\n\nThe final-state JSON of `sandbox run --state-out`, as a dict: every body and "
          "constraint in scene order (error, impulse), the energy.")
      .def(
          "save",
          [](const PythonWorld& world, const py::object& path) {
            try {
              world.save(pathText(path));
            } catch (const CommandError& e) {  // an unwritable path
              PyErr_SetString(PyExc_OSError, e.what());
              throw py::error_already_set();
            }
          },
          py::arg("path"),
          "save(path)\n\nWrites state() as `sandbox run --state-out` does, byte for byte (whole or not at all).")
      .def(
          "trace",
          [](PythonWorld& world, long steps, const py::object& constraints, const py::object& asFrame) {
            if (steps < 0) throw py::value_error("steps: expected a number of steps >= 0, got " + std::to_string(steps));
            const std::vector<std::string> names = constraintList(constraints);
            const std::optional<bool> frame = frameChoice(asFrame);
            ColumnTable table = [&] {
              py::gil_scoped_release release;
              return world.trace(steps, names);
            }();
            return table.toFrameOrArrays(frame);
          },
          py::arg("steps") = 1, py::kw_only(), py::arg("constraints") = py::none(), py::arg("as_frame") = py::none(),
          traceDoc)
      .def(
          "snapshot",
          [](const PythonWorld& world, std::pair<int, int> size, const py::object& overlay, const std::string& colourBy,
             const std::string& labels, const std::optional<std::string>& highlight) {
            tether::sandbox::FrameLook frame;
            frame.size = std::to_string(size.first) + "x" + std::to_string(size.second);
            if (py::isinstance<py::bool_>(overlay) || overlay.is_none()) {
              if (!overlay.is_none() && overlay.cast<bool>()) frame.overlay = "text";
            } else if (py::isinstance<py::str>(overlay)) {
              frame.overlay = overlay.cast<std::string>();
            } else {
              throw py::type_error("overlay: expected False, True or 'solver'");
            }
            frame.colourBy = colourBy;
            frame.labels = labels;
            frame.highlight = highlight.value_or("");
            tether::sandbox::Snapshot snapshot;
            {
              py::gil_scoped_release release;
              snapshot = world.snapshot(frame);
            }
            return rgbArray(snapshot.image);
          },
          py::kw_only(), py::arg("size") = std::pair<int, int>(1280, 720), py::arg("overlay") = false,
          py::arg("colour_by") = "error", py::arg("labels") = "none", py::arg("highlight") = py::none(), snapshotDoc)
      .def(
          "compare",
          [](const PythonWorld& world, const py::object& solvers, const py::object& asFrame, const py::kwargs& duration) {
            SimulationOptions options = world.options();
            options.steps.reset();
            options.time.reset();
            for (const auto& [key, value] : duration) {
              const std::string name = key.cast<std::string>();
              if (name != "steps" && name != "time") {
                throw py::type_error("compare() got an unexpected keyword argument '" + name + "' (steps, time)");
              }
            }
            tether::python::readSettings(duration, options, true, "compare");
            return comparison(world.sceneArgument(), options, solvers, asFrame);
          },
          py::arg("solvers") = "all", py::kw_only(), py::arg("as_frame") = py::none(),
          "compare(solvers='all', steps=None, time=None, as_frame=None)\n\ntether.compare() of this world's scene "
          "and settings, from the scene's start (not from where this world is).")
      .def("__repr__", &describe);
}
