// Mass properties against brute-force integration over a fine grid of cells (the
// inertia of a uniform body is the sum of m_cell |r_perp|^2), so the closed forms in
// Shape.cpp (parallel-axis terms of capsules in particular) are checked independently.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "physics/body/Shape.h"

namespace tether {
namespace {

// Inside test for a capsule along x: distance to the segment [-l, l] below r.
bool insideCapsule(double x, double yzSquared, double r, double l) {
  const double dx = std::max(std::abs(x) - l, 0.0);
  return dx * dx + yzSquared <= r * r;
}

TEST(ShapeInertia, Capsule2DMatchesGridIntegration) {
  const double r = 0.3, l = 0.8, mass = 2.0;
  const int n = 1600;
  const double xMax = l + r, yMax = r;
  const double dx = 2 * xMax / n, dy = 2 * yMax / n;
  double area = 0, second = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -xMax + (i + 0.5) * dx, y = -yMax + (j + 0.5) * dy;
      if (insideCapsule(x, y * y, r, l)) {
        area += dx * dy;
        second += (x * x + y * y) * dx * dy;
      }
    }
  }
  const Shape<2> capsule = Shape<2>::capsule(r, l);
  EXPECT_NEAR(shapeMeasure(capsule), area, 1e-3 * area);
  const double inertia = mass * second / area;
  EXPECT_NEAR(1.0 / shapeInverseInertia(capsule, mass), inertia, 1e-3 * inertia);
}

TEST(ShapeInertia, Capsule3DMatchesGridIntegration) {
  const double r = 0.25, l = 0.5, mass = 3.0;
  const int n = 240;
  const double xMax = l + r;
  const double dx = 2 * xMax / n, dyz = 2 * r / n;
  double volume = 0, axial = 0, transverse = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -xMax + (i + 0.5) * dx;
    for (int j = 0; j < n; ++j) {
      const double y = -r + (j + 0.5) * dyz;
      for (int k = 0; k < n; ++k) {
        const double z = -r + (k + 0.5) * dyz;
        if (!insideCapsule(x, y * y + z * z, r, l)) continue;
        const double dv = dx * dyz * dyz;
        volume += dv;
        axial += (y * y + z * z) * dv;
        transverse += (x * x + z * z) * dv;
      }
    }
  }
  const Shape<3> capsule = Shape<3>::capsule(r, l);
  EXPECT_NEAR(shapeMeasure(capsule), volume, 5e-3 * volume);
  const Eigen::Vector3d inverse = shapeInverseInertia(capsule, mass);
  EXPECT_NEAR(1.0 / inverse.x(), mass * axial / volume, 5e-3 * mass * axial / volume);
  EXPECT_NEAR(1.0 / inverse.y(), mass * transverse / volume, 5e-3 * mass * transverse / volume);
  EXPECT_DOUBLE_EQ(inverse.y(), inverse.z());
}

TEST(ShapeInertia, BoxAndSphereClosedForms) {
  // Textbook values: a 2 x 4 plate of 3 kg, I = m (w^2 + h^2) / 12 = 5; a solid sphere
  // 2/5 m r^2; a disc m r^2 / 2.
  EXPECT_DOUBLE_EQ(1.0 / shapeInverseInertia(Shape<2>::box({1.0, 2.0}), 3.0), 5.0);
  EXPECT_DOUBLE_EQ(1.0 / shapeInverseInertia(Shape<2>::sphere(2.0), 3.0), 6.0);
  const Eigen::Vector3d sphere = shapeInverseInertia(Shape<3>::sphere(2.0), 5.0);
  EXPECT_DOUBLE_EQ(1.0 / sphere.x(), 8.0);
  const Eigen::Vector3d box = shapeInverseInertia(Shape<3>::box({1.0, 2.0, 3.0}), 12.0);
  EXPECT_DOUBLE_EQ(1.0 / box.x(), 12.0 * (16.0 + 36.0) / 12.0);
  EXPECT_DOUBLE_EQ(1.0 / box.z(), 12.0 * (4.0 + 16.0) / 12.0);
  EXPECT_EQ(shapeInverseInertia(Shape<2>::point(), 1.0), 0.0);
}

}  // namespace
}  // namespace tether
