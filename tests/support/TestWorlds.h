#pragma once
// Small worlds built in code for the physics tests.

#include <memory>
#include <string>

#include "physics/constraints/BallSocketConstraint.h"
#include "physics/constraints/DistanceConstraint.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/world/World.h"

namespace tether::testing {

template <int D>
WorldSettings<D> settingsWith(typename Space<D>::Vec gravity, double dt, int iterations,
                              double beta = 0.1, bool warmStart = true, int substeps = 1) {
  WorldSettings<D> s;
  s.gravity = gravity;
  s.dt = dt;
  s.solver.iterations = iterations;
  s.solver.substeps = substeps;
  s.solver.beta = beta;
  s.solver.warmStart = warmStart;
  return s;
}

// mass 0 makes the body static.
template <int D>
int addBody(World<D>& world, const std::string& name, const Shape<D>& shape,
            const typename Space<D>::Vec& position, double mass) {
  Body<D> body;
  body.name = name;
  body.shape = shape;
  body.position = position;
  body.setMass(mass);
  return world.addBody(std::move(body));
}

template <int D>
void addRod(World<D>& world, int a, int b, double length) {
  const auto zero = Space<D>::zeroVec();
  world.addConstraint(std::make_unique<DistanceConstraint<D>>(
      "rod" + std::to_string(world.constraints().size() + 1), a, b, zero, zero, length));
}

// A chain of point masses hanging straight down from a static pin at the origin
// (exactly at rest when there is no error): link i at -i * length along y.
template <int D>
World<D> hangingChain(int links, double length, double mass, const WorldSettings<D>& settings) {
  using Vec = typename Space<D>::Vec;
  World<D> world(settings);
  int previous = addBody<D>(world, "pin", Shape<D>::point(), Vec::Zero(), 0.0);
  for (int i = 1; i <= links; ++i) {
    const int link = addBody<D>(world, "link" + std::to_string(i), Shape<D>::point(),
                                Vec(-double(i) * length * Vec::Unit(1)), mass);
    addRod(world, previous, link, length);
    previous = link;
  }
  return world;
}

// Runs phases until the world is about to run `phase`.
template <int D>
void advanceTo(World<D>& world, StepPhase phase) {
  do world.advancePhase();
  while (world.phase() != phase);
}

}  // namespace tether::testing
