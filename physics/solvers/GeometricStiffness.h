#pragma once
// The curvature of a row in one body's coordinates, for a position-level solver (AVBD).
//
// A body's coordinates are q = [x, theta] (2D: 3 of them; 3D: 6, theta a small rotation
// vector). J gives dC/dq; the second derivative H = d^2C/dq^2 is what AVBD's geometric
// stiffness term is made of. For a row at the anchor p = x + R r (world arm r) along a
// direction n, C = n . (pB - pA) (minus the length for a distance row):
//
//   dp/dq = P = [I, A],  A = -[r]x (3D), A = perp(r) = (-r_y, r_x) (2D)
//   H_B = P^T Hn P + n . d^2p/dtheta^2,   H_A = P^T Hn P - n . d^2p/dtheta^2
//   Hn  = (I - n n^T) / |d|  when n turns with d (Row::curvature = 1 / |d|), else 0
//   n . d^2p/dtheta^2 = -n . r (2D),  (n r^T + r n^T) / 2 - (n . r) I (3D)
//
// AVBD uses it lumped onto the diagonal, G = diag(|column k of H|) |f|, which keeps the
// body's block positive definite whatever the sign of H (Giles, Diaz and Yuksel,
// "Augmented Vertex Block Descent", SIGGRAPH 2025, Sec. 3.5; the same lumping as their
// 2D demo's spring and joint).

#include <Eigen/Dense>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
inline constexpr int bodyCoordinates = D == 2 ? 3 : 6;
template <int D>
using BodyVector = Eigen::Matrix<double, bodyCoordinates<D>, 1>;
template <int D>
using BodyMatrix = Eigen::Matrix<double, bodyCoordinates<D>, bodyCoordinates<D>>;

// diag(|column k of H|) of the row in the coordinates of its body A (onB false) or B.
template <int D>
BodyVector<D> lumpedHessian(const Row<D>& row, bool onB) {
  constexpr int N = bodyCoordinates<D>;
  const auto& r = onB ? row.armB : row.armA;
  if (row.curvature == 0.0 && r.isZero()) return BodyVector<D>::Zero();  // linear in the pose
  const auto& n = row.linearB;
  const double side = onB ? 1.0 : -1.0;
  BodyMatrix<D> H = BodyMatrix<D>::Zero();
  Eigen::Matrix<double, D, N> P;
  P.template leftCols<D>().setIdentity();
  if constexpr (D == 2) {
    P.col(2) = Eigen::Vector2d(-r.y(), r.x());
    H(2, 2) = side * -n.dot(r);
  } else {
    Eigen::Matrix3d crossR;
    crossR << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    P.template rightCols<3>() = -crossR;
    H.template bottomRightCorner<3, 3>() =
        side * (0.5 * (n * r.transpose() + r * n.transpose()) - n.dot(r) * Eigen::Matrix3d::Identity());
  }
  if (row.curvature != 0.0) {
    const Eigen::Matrix<double, D, D> turning =
        row.curvature * (Eigen::Matrix<double, D, D>::Identity() - n * n.transpose());
    H += P.transpose() * turning * P;
  }
  return H.colwise().norm().transpose();
}

}  // namespace tether
