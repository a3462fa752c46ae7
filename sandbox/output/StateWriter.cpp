#include "sandbox/output/StateWriter.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "physics/world/Measures.h"
#include "sandbox/commands/CommandError.h"

namespace tether::sandbox {

namespace {

using ordered_json = nlohmann::ordered_json;

template <typename Vec>
ordered_json vectorJson(const Vec& v) {
  ordered_json array = ordered_json::array();
  for (int k = 0; k < v.size(); ++k) array.push_back(v[k]);
  return array;
}

ordered_json rotationJson(double angle) { return angle; }
ordered_json rotationJson(const Eigen::Quaterniond& q) { return ordered_json::array({q.w(), q.x(), q.y(), q.z()}); }

ordered_json angularJson(double w) { return w; }
ordered_json angularJson(const Eigen::Vector3d& w) { return vectorJson(w); }

ordered_json numbers(const std::vector<double>& values) { return ordered_json(values); }
ordered_json rowsJson(const std::array<double, 8>& values, int rows) {
  return ordered_json(std::vector<double>(values.begin(), values.begin() + rows));
}

// The first number in value that is not finite, as the path to it ("" when all are).
std::string firstNonFinite(const ordered_json& value, const std::string& path) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) return path.empty() ? "(top level)" : path;
  if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i) {
      if (auto found = firstNonFinite(value[i], path + "[" + std::to_string(i) + "]"); !found.empty()) return found;
    }
  } else if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (auto found = firstNonFinite(it.value(), path.empty() ? it.key() : path + "." + it.key()); !found.empty()) {
        return found;
      }
    }
  }
  return "";
}

// Everything the next step depends on (WorldState.h), every body (a controller's too).
template <int D>
ordered_json resumeJson(const World<D>& world) {
  const WorldState<D> state = world.saveState();
  ordered_json resume;
  resume["format"] = 1;
  resume["step_count"] = state.stepCount;
  resume["time_base"] = state.timeBase;
  resume["steps_at_time_base"] = state.stepsAtTimeBase;
  ordered_json bodies = ordered_json::array();
  for (const BodyState<D>& b : state.bodies) {
    bodies.push_back({{"position", vectorJson(b.position)},
                      {"orientation", rotationJson(b.rotation)},
                      {"linear_velocity", vectorJson(b.linearVelocity)},
                      {"angular_velocity", angularJson(b.angularVelocity)},
                      {"force", vectorJson(b.force)},
                      {"torque", angularJson(b.torque)}});
  }
  resume["bodies"] = std::move(bodies);
  ordered_json constraints = ordered_json::array();
  size_t saved = 0;
  for (const auto& constraint : world.constraints()) {
    if (constraint->userInput()) continue;  // a grab: not part of the state
    const ConstraintState& c = state.constraints[saved++];
    const int rows = constraint->rowCount();
    ordered_json saved = {{"warm_start", rowsJson(c.warmStart, rows)}, {"last_step", rowsJson(c.lastStep, rows)}, {"own", numbers(c.own)}};
    if (c.broken) saved["broken"] = true;  // only then: states of unbroken scenes read as before
    constraints.push_back(std::move(saved));
  }
  resume["constraints"] = std::move(constraints);
  ordered_json contacts = ordered_json::array();
  for (const ContactState<D>& c : state.contacts) {
    contacts.push_back({{"a", c.bodyA},
                        {"b", c.bodyB},
                        {"feature", c.feature},
                        {"anchor_a", vectorJson(c.anchorA)},
                        {"anchor_b", vectorJson(c.anchorB)},
                        {"normal", vectorJson(c.normal)},
                        {"friction", c.friction},
                        {"restitution", c.restitution},
                        {"warm_start", rowsJson(c.warmStart, D)},
                        {"last_step", rowsJson(c.lastStep, D)}});
  }
  resume["contacts"] = std::move(contacts);
  ordered_json controllers = ordered_json::array();
  for (const OwnState& c : state.controllers) controllers.push_back(numbers(c));
  resume["controllers"] = std::move(controllers);
  resume["solver"] = numbers(state.solver);
  return resume;
}

}  // namespace

template <int D>
void writeState(std::ostream& out, const SceneInfo& info, const World<D>& world) {
  ordered_json state;
  state["scene"] = info.name;
  state["dimension"] = D;
  state["time"] = world.time();
  state["steps"] = world.stepCount();
  const auto& settings = world.settings();
  state["solver"] = {{"type", settings.solver.type},
                     {"dt", settings.dt},
                     {"iterations", settings.solver.iterations},
                     {"substeps", settings.solver.substeps},
                     {"beta", settings.solver.beta},
                     {"slop", settings.solver.slop},
                     {"warm_start", settings.solver.warmStart}};

  ordered_json bodies = ordered_json::array();
  for (const Body<D>& body : world.bodies()) {
    if (body.helper) continue;  // a controller's, not the scene's
    bodies.push_back({{"name", body.name},
                      {"position", vectorJson(body.position)},
                      {"orientation", rotationJson(body.rotation)},
                      {"linear_velocity", vectorJson(body.linearVelocity)},
                      {"angular_velocity", angularJson(body.angularVelocity)}});
  }
  state["bodies"] = std::move(bodies);

  ordered_json constraints = ordered_json::array();
  for (const auto& constraint : world.constraints()) {
    const int rows = constraint->rowCount();
    const auto& impulse = constraint->lastStepImpulse();
    ordered_json impulseJson = rows > 1 ? rowsJson(impulse, rows) : ordered_json(impulse[0]);
    ordered_json entry = {{"name", constraint->name()},
                          {"type", constraint->typeName()},
                          {"error", constraint->broken() ? 0.0 : constraint->positionError(world.bodies())},
                          {"impulse", std::move(impulseJson)}};
    // A breakable constraint says whether it broke (BreakLimit.h); a broken one holds
    // nothing, so it has no error.
    if (constraint->breakLimit().breakable()) entry["broken"] = constraint->broken();
    constraints.push_back(std::move(entry));
  }
  state["constraints"] = std::move(constraints);

  const double kinetic = kineticEnergy(world), potential = potentialEnergy(world);
  state["energy"] = {{"kinetic", kinetic}, {"potential", potential}, {"total", kinetic + potential}};
  state["resume"] = resumeJson(world);
  if (const std::string where = firstNonFinite(state, ""); !where.empty()) {
    throw CommandError("the simulation diverged: the state's " + where + " is not finite (after step " +
                           std::to_string(world.stepCount()) + "); no output written",
                       exitDiverged);
  }
  out << state.dump(2) << '\n';
}

template void writeState<2>(std::ostream&, const SceneInfo&, const World<2>&);
template void writeState<3>(std::ostream&, const SceneInfo&, const World<3>&);

}  // namespace tether::sandbox
