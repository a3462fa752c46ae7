#pragma once
// Box2D 2.4.1 (Debian libbox2d-dev) as a bench peer, on 2D scenes: the same bodies
// (masses and inertias set directly, no fixtures: a scene without contacts collides
// nothing) and its own joints for Tether's: revolute for a pin or a 2D hinge, distance
// with min = max = length for a rod, with min 0 and max = length for a rope, with
// stiffness and damping for a spring, weld for a weld. Box2D steps with velocity and
// position iterations (warm starting on); S substeps are S calls of Step(dt / S).
// The solver's time is Box2D's own profile (b2Profile: solveInit, solveVelocity,
// solvePosition), in single-precision floats like the rest of Box2D.

#include <memory>

#include "sandbox/bench/BenchSimulation.h"

namespace tether::sandbox {

std::unique_ptr<BenchSimulation<2>> makeBox2DSimulation(const Effort& effort, const World<2>& scene);

}  // namespace tether::sandbox
