// Every constraint's Jacobian equals the derivative of its own C: for random poses and
// velocities, J v (from the rows) matches the central finite difference
// (C(x + eps v) - C(x - eps v)) / (2 eps), where the poses are moved by Eigen directly,
// not by the world's integrator. The effective mass is checked against a dense
// J M^-1 J^T assembled here from the bodies' mass and inertia.

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "physics/collision/ContactConstraint.h"
#include "physics/constraints/BallSocketConstraint.h"
#include "physics/constraints/DistanceConstraint.h"
#include "physics/constraints/HingeConstraint.h"
#include "physics/constraints/MouseConstraint.h"
#include "physics/constraints/OrientationConstraint.h"
#include "physics/constraints/PrismaticConstraint.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/constraints/SpringConstraint.h"
#include "physics/constraints/WeldConstraint.h"

namespace tether {
namespace {

template <int D>
struct RandomScene {
  using S = Space<D>;
  using Vec = typename S::Vec;

  std::mt19937 rng;
  std::uniform_real_distribution<double> unit{-1.0, 1.0};

  explicit RandomScene(unsigned seed) : rng(seed) {}

  Vec vec(double scale) {
    Vec v;
    for (int k = 0; k < D; ++k) v[k] = scale * unit(rng);
    return v;
  }
  typename S::Angular angular(double scale) {
    if constexpr (D == 2) return scale * unit(rng);
    else return vec(scale);
  }
  typename S::Rotation rotation() {
    if constexpr (D == 2) {
      return 3.0 * unit(rng);
    } else {
      Eigen::Quaterniond q(unit(rng), unit(rng), unit(rng), unit(rng));
      return q.normalized();
    }
  }
  Body<D> body(bool isStatic) {
    Body<D> b;
    b.shape = Shape<D>::box(Vec(Vec::Constant(0.3) + vec(0.2).cwiseAbs()));
    b.position = vec(2.0);
    b.rotation = rotation();
    b.setMass(isStatic ? 0.0 : 0.5 + std::abs(unit(rng)) * 3.0);
    b.linearVelocity = vec(1.0);
    b.angularVelocity = angular(2.0);
    return b;
  }
};

// The body moved along its velocity for time eps (rotation by Eigen's exact map).
template <int D>
Body<D> moved(Body<D> body, double eps) {
  body.position += eps * body.linearVelocity;
  if constexpr (D == 2) {
    body.rotation += eps * body.angularVelocity;
  } else {
    const Eigen::Vector3d w = body.angularVelocity;
    body.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(eps * w.norm(), w.normalized())) * body.rotation;
  }
  return body;
}

// J M^-1 J^T from dense matrices, independent of the row's own M^-1 J^T blocks.
template <int D>
double denseK(const Row<D>& row, const std::vector<Body<D>>& bodies) {
  constexpr int A = Space<D>::angularDimension;
  constexpr int n = 2 * (D + A);
  Eigen::Matrix<double, 1, n> J;
  Eigen::Matrix<double, n, n> inverseMass = Eigen::Matrix<double, n, n>::Zero();
  auto angularBlock = [](const auto& a) {
    Eigen::Matrix<double, A, 1> v;
    if constexpr (A == 1) v[0] = a; else v = a;
    return v;
  };
  J << row.linearA.transpose(), angularBlock(row.angularA).transpose(), row.linearB.transpose(),
      angularBlock(row.angularB).transpose();
  for (int side = 0; side < 2; ++side) {
    const Body<D>& body = bodies[side == 0 ? row.bodyA : row.bodyB];
    const int o = side * (D + A);
    inverseMass.block(o, o, D, D) = body.inverseMass * Eigen::Matrix<double, D, D>::Identity();
    if constexpr (D == 2) {
      inverseMass(o + D, o + D) = body.inverseInertiaLocal;
    } else {
      const Eigen::Matrix3d R = body.rotation.toRotationMatrix();
      inverseMass.block(o + D, o + D, 3, 3) = R * body.inverseInertiaLocal.asDiagonal() * R.transpose();
    }
  }
  return (J * inverseMass * J.transpose())(0, 0);
}

template <int D>
void checkConstraint(const Constraint<D>& constraint, const std::vector<Body<D>>& bodies) {
  const int rows = constraint.rowCount();
  std::vector<Row<D>> built(static_cast<size_t>(rows));
  constraint.buildRows(bodies, built.data());

  constexpr double eps = 1e-6;
  std::vector<Body<D>> plus = bodies, minus = bodies;
  for (size_t i = 0; i < bodies.size(); ++i) {
    plus[i] = moved(bodies[i], eps);
    minus[i] = moved(bodies[i], -eps);
  }
  const size_t n = static_cast<size_t>(rows);
  std::vector<double> C(n), Cplus(n), Cminus(n);
  constraint.evaluate(bodies, C.data());
  constraint.evaluate(plus, Cplus.data());
  constraint.evaluate(minus, Cminus.data());

  for (int j = 0; j < rows; ++j) {
    const Row<D>& row = built[size_t(j)];
    EXPECT_DOUBLE_EQ(row.C, C[size_t(j)]) << constraint.typeName() << " row " << j;
    const double jv = jacobianTimesVelocity<D>(row, bodies);
    // A motor's and a friction row's C is 0 by definition: J is a velocity, not dC/dt.
    if (row.kind == RowKind::Motor || row.frictionNormalOffset != 0) continue;
    const double finiteDifference = (Cplus[size_t(j)] - Cminus[size_t(j)]) / (2.0 * eps);
    EXPECT_NEAR(jv, finiteDifference, 1e-6 * (1.0 + std::abs(jv)))
        << constraint.typeName() << " row " << j << " in " << D << "D";
    const double K = denseK(row, bodies);
    ASSERT_GT(K, 0.0);
    EXPECT_NEAR(row.effectiveMass, 1.0 / K, 1e-12 / K) << constraint.typeName() << " row " << j;
  }
}

template <int D>
void checkAllTypes(unsigned seed, bool staticA) {
  RandomScene<D> random(seed);
  std::vector<Body<D>> bodies = {random.body(staticA), random.body(false)};
  const auto anchorA = random.vec(0.5), anchorB = random.vec(0.5);
  checkConstraint(DistanceConstraint<D>("rod", 0, 1, anchorA, anchorB, 1.3), bodies);
  checkConstraint(RopeConstraint<D>("rope", 0, 1, anchorA, anchorB, 0.7), bodies);
  checkConstraint(BallSocketConstraint<D>("ball", 0, 1, anchorA, anchorB), bodies);
  checkConstraint(SpringConstraint<D>("spring", 0, 1, anchorA, anchorB, 0.9, 5.0, 0.3), bodies);
  // The joints that hold an orientation start at their rest rotation (C = 0 there for
  // the angular rows; in 3D their J is exact at C = 0).
  AxisDrive<D> drive;
  drive.limited = drive.motor = true;
  drive.lower = -0.5, drive.upper = 0.7, drive.speed = 1.0, drive.maxForce = 10.0;
  const auto axis = random.vec(1.0).normalized();
  checkConstraint(HingeConstraint<D>("hinge", bodies, 0, 1, anchorA, anchorB, axis, drive), bodies);
  checkConstraint(PrismaticConstraint<D>("slider", bodies, 0, 1, anchorA, anchorB, axis, drive), bodies);
  checkConstraint(WeldConstraint<D>("weld", bodies, 0, 1, anchorA, anchorB), bodies);
  checkConstraint(OrientationConstraint<D>("orientation", bodies, 0, 1, 0.0, 0.0), bodies);
  // A contact made where the bodies are now, normal from a random direction.
  ContactPoint<D> point{0, 1, random.vec(1.0).normalized(), bodies[0].worldPoint(anchorA), bodies[1].worldPoint(anchorB), 0.0, 0};
  checkConstraint(ContactConstraint<D>("contact", point, bodies[0], bodies[1], 0.5, 0.0), bodies);
  // A grab: from a static helper body at the origin (its anchor is the target) to B.
  std::vector<Body<D>> withHelper = bodies;
  withHelper.emplace_back().makeStatic();
  checkConstraint(MouseConstraint<D>("grab", 2, 1, random.vec(2.0), anchorB, 50.0, SpringStiffness{5.0, 0.7, 0.0, 0.0}),
                  withHelper);
}

// The 2D weld's angular row is exact at any error, not only at C = 0.
TEST(Jacobian, WeldIsExactAwayFromRest2D) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    RandomScene<2> random(seed);
    std::vector<Body<2>> bodies = {random.body(false), random.body(false)};
    const WeldConstraint<2> weld("weld", bodies, 0, 1, random.vec(0.5), random.vec(0.5));
    bodies[1].rotation += 0.4;
    checkConstraint(weld, bodies);
  }
}

TEST(Jacobian, MatchesFiniteDifferenceOfC2D) {
  for (unsigned seed = 1; seed <= 50; ++seed) checkAllTypes<2>(seed, seed % 5 == 0);
}

TEST(Jacobian, MatchesFiniteDifferenceOfC3D) {
  for (unsigned seed = 1; seed <= 50; ++seed) checkAllTypes<3>(seed, seed % 5 == 0);
}

}  // namespace
}  // namespace tether
