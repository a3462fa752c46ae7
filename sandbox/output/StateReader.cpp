#include "sandbox/output/StateReader.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "physics/scene/JsonFields.h"
#include "physics/scene/JsonPrescan.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/SceneCatalog.h"

namespace tether::sandbox {

namespace {

using nlohmann::json;

// An array of finite numbers, at most `most` of them.
std::vector<double> readNumbers(JsonFields& fields, const std::string& key, size_t most = 100000) {
  const json& value = fields.require(key, "an array of numbers");
  if (!value.is_array() || value.size() > most) fields.failValue(key, "an array of at most " + std::to_string(most) + " numbers", value);
  std::vector<double> numbers;
  for (const json& x : value) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) fields.failValue(key, "finite numbers", value);
    numbers.push_back(x.get<double>());
  }
  return numbers;
}

std::array<double, 8> readRows(JsonFields& fields, const std::string& key, size_t rows) {
  const std::vector<double> numbers = readNumbers(fields, key, 8);
  if (numbers.size() != rows) fields.fail(key, "expected " + std::to_string(rows) + " numbers, one per row");
  std::array<double, 8> values{};
  std::copy(numbers.begin(), numbers.end(), values.begin());
  return values;
}

template <int D>
typename Space<D>::Vec readVector(JsonFields& fields, const std::string& key) {
  const auto v = fields.vector<D>(key);
  if (!v) fields.fail(key, "missing; expected " + std::to_string(D) + " numbers");
  return *v;
}

template <int D>
typename Space<D>::Angular readAngular(JsonFields& fields, const std::string& key) {
  if constexpr (D == 2) {
    const auto w = fields.number(key);
    if (!w) fields.fail(key, "missing; expected a number");
    return *w;
  } else {
    return readVector<3>(fields, key);
  }
}

template <int D>
typename Space<D>::Rotation readRotation(JsonFields& fields) {
  if constexpr (D == 2) {
    return readAngular<2>(fields, "orientation");
  } else {
    const std::vector<double> q = readNumbers(fields, "orientation", 4);
    const Eigen::Quaterniond rotation = q.size() == 4 ? Eigen::Quaterniond(q[0], q[1], q[2], q[3]) : Eigen::Quaterniond(0, 0, 0, 0);
    if (q.size() != 4 || std::abs(rotation.norm() - 1.0) > 1e-9) {
      fields.fail("orientation", "expected a unit quaternion [w, x, y, z]");
    }
    return rotation;
  }
}

template <int D>
WorldState<D> readState(JsonFields& resume, const World<D>& world) {
  WorldState<D> state;
  const auto format = resume.integer("format", 1, 1);
  if (!format) resume.fail("format", "missing; expected 1");
  state.stepCount = long(resume.number("step_count").value_or(-1.0));
  if (state.stepCount < 0) resume.fail("step_count", "missing; expected the steps done");
  state.timeBase = resume.number("time_base").value_or(0.0);
  state.stepsAtTimeBase = long(resume.number("steps_at_time_base").value_or(0.0));
  const json& bodies = resume.require("bodies", "an array of bodies");
  if (!bodies.is_array() || bodies.size() != world.bodies().size()) {
    resume.fail("bodies", "expected " + std::to_string(world.bodies().size()) + " bodies, as many as the scene has");
  }
  for (size_t i = 0; i < bodies.size(); ++i) {
    JsonFields b(bodies[i], resume.file(), resume.fieldPath("bodies[" + std::to_string(i) + "]"));
    BodyState<D> s;
    s.position = readVector<D>(b, "position");
    s.rotation = readRotation<D>(b);
    s.linearVelocity = readVector<D>(b, "linear_velocity");
    s.angularVelocity = readAngular<D>(b, "angular_velocity");
    s.force = readVector<D>(b, "force");
    s.torque = readAngular<D>(b, "torque");
    b.rejectUnknownFields();
    state.bodies.push_back(s);
  }
  // The constraints a state holds: not the user's input (a grab, WorldState.h).
  std::vector<const Constraint<D>*> saved;
  for (const auto& constraint : world.constraints()) {
    if (!constraint->userInput()) saved.push_back(constraint.get());
  }
  const json& constraints = resume.require("constraints", "an array of constraints");
  if (!constraints.is_array() || constraints.size() != saved.size()) {
    resume.fail("constraints", "expected " + std::to_string(saved.size()) + " constraints, as many as the scene has");
  }
  for (size_t i = 0; i < constraints.size(); ++i) {
    JsonFields c(constraints[i], resume.file(), resume.fieldPath("constraints[" + std::to_string(i) + "]"));
    const size_t rows = size_t(saved[i]->rowCount());
    ConstraintState s;
    s.warmStart = readRows(c, "warm_start", rows);
    s.lastStep = readRows(c, "last_step", rows);
    s.own = readNumbers(c, "own");
    s.broken = c.boolean("broken").value_or(false);
    c.rejectUnknownFields();
    state.constraints.push_back(std::move(s));
  }
  const json& contacts = resume.require("contacts", "an array of contacts");
  if (!contacts.is_array()) resume.failValue("contacts", "an array of contacts", contacts);
  for (size_t i = 0; i < contacts.size(); ++i) {
    JsonFields c(contacts[i], resume.file(), resume.fieldPath("contacts[" + std::to_string(i) + "]"));
    ContactState<D> s;
    const int last = int(world.bodies().size()) - 1;
    s.bodyA = *c.integer("a", 0, last);
    s.bodyB = *c.integer("b", 0, last);
    s.feature = c.integer("feature", 0).value_or(0);
    s.anchorA = readVector<D>(c, "anchor_a");
    s.anchorB = readVector<D>(c, "anchor_b");
    s.normal = readVector<D>(c, "normal");
    s.friction = c.nonNegative("friction").value_or(0.0);
    s.restitution = c.inRange("restitution", 0.0, 1.0).value_or(0.0);
    s.warmStart = readRows(c, "warm_start", D);
    s.lastStep = readRows(c, "last_step", D);
    c.rejectUnknownFields();
    state.contacts.push_back(s);
  }
  const json& controllers = resume.require("controllers", "an array of controller states");
  if (!controllers.is_array()) resume.failValue("controllers", "an array", controllers);
  for (size_t i = 0; i < controllers.size(); ++i) {
    json wrapper = {{"state", controllers[i]}};
    JsonFields c(wrapper, resume.file(), resume.fieldPath("controllers[" + std::to_string(i) + "]"));
    state.controllers.push_back(readNumbers(c, "state"));
  }
  state.solver = readNumbers(resume, "solver");
  resume.rejectUnknownFields();
  return state;
}

}  // namespace

template <int D>
void resumeFromState(const std::string& path, const SceneInfo& info, World<D>& world) {
  const std::string text = readTextFile(path);
  try {
    prescanJson(text, path);
    json document;
    try {
      document = json::parse(text);
    } catch (const json::exception& e) {
      throw SceneError(path, "", std::string("invalid JSON: ") + e.what());
    }
    JsonFields root(document, path, "");
    const json* scene = root.find("scene");
    if (!scene || !scene->is_string() || scene->get<std::string>() != info.name) {
      root.fail("scene", "the state of another scene (this one is \"" + info.name + "\")");
    }
    const json* dimension = root.find("dimension");
    if (!dimension || *dimension != D) root.fail("dimension", "expected " + std::to_string(D) + ", as the scene");
    const json* resume = root.find("resume");
    if (!resume) {
      root.fail("resume", "missing: a state file written by `sandbox run --state-out` holds it");
    }
    JsonFields fields(*resume, path, "resume");
    world.restoreState(readState<D>(fields, world));
  } catch (const SceneError& e) {
    throw CommandError(e.what());
  } catch (const std::invalid_argument& e) {
    throw CommandError("--resume: " + path + ": " + e.what());
  }
}

template void resumeFromState<2>(const std::string&, const SceneInfo&, World<2>&);
template void resumeFromState<3>(const std::string&, const SceneInfo&, World<3>&);

}  // namespace tether::sandbox
