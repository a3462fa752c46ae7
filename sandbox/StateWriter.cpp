#include "sandbox/StateWriter.h"

#include <nlohmann/json.hpp>

#include "physics/world/Measures.h"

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
ordered_json rotationJson(const Eigen::Quaterniond& q) {
  return ordered_json::array({q.w(), q.x(), q.y(), q.z()});
}

ordered_json angularJson(double w) { return w; }
ordered_json angularJson(const Eigen::Vector3d& w) { return vectorJson(w); }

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
    ordered_json impulseJson = impulse[0];
    if (rows > 1) {
      impulseJson = ordered_json::array();
      for (int j = 0; j < rows; ++j) impulseJson.push_back(impulse[j]);
    }
    constraints.push_back({{"name", constraint->name()},
                           {"type", constraint->typeName()},
                           {"error", constraint->positionError(world.bodies())},
                           {"impulse", std::move(impulseJson)}});
  }
  state["constraints"] = std::move(constraints);

  const double kinetic = kineticEnergy(world), potential = potentialEnergy(world);
  state["energy"] = {{"kinetic", kinetic}, {"potential", potential}, {"total", kinetic + potential}};
  out << state.dump(2) << '\n';
}

template void writeState<2>(std::ostream&, const SceneInfo&, const World<2>&);
template void writeState<3>(std::ostream&, const SceneInfo&, const World<3>&);

}  // namespace tether::sandbox
