#pragma once
// Bullet 3.24 (Debian libbullet-dev, its double-precision build) as a bench peer, on 3D
// scenes and on 2D ones built in the z = 0 plane (linear factor (1, 1, 0), angular
// factor (0, 0, 1)). Three of its solvers:
//
//   bullet-si         btDiscreteDynamicsWorld with btSequentialImpulseConstraintSolver
//                     (Bullet's default: warm starting, ERP 0.2; joints are not warm
//                     started), iterations swept;
//   bullet-mlcp       the same world with btMLCPSolver over btDantzigSolver: the joint
//                     rows as one dense mixed LCP, solved directly (cubic in the rows);
//   bullet-multibody  btMultiBodyDynamicsWorld: each tree of bodies hanging from a static
//                     one becomes a btMultiBody (Featherstone's articulated bodies, reduced
//                     coordinates: its joints cannot come apart), for scenes whose
//                     constraint graph is such a tree of pins and welds.
//
// Joints: btPoint2PointConstraint for a pin (in 2D it also solves the trivial z row),
// btFixedConstraint for a weld; Bullet has no distance joint, so rods, ropes and
// springs are reported as unsupported. The solver's time is the world's
// solveConstraints (for the multibody world this includes the articulated-body forward
// dynamics). Bodies never sleep. S substeps are S calls of stepSimulation(dt / S, 0).

#include <memory>

#include "sandbox/bench/BenchSimulation.h"

namespace tether::sandbox {

template <int D>
std::unique_ptr<BenchSimulation<D>> makeBulletSimulation(const Contender& contender, const Effort& effort,
                                                         const World<D>& scene);

}  // namespace tether::sandbox
