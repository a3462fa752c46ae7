#pragma once
// The corners of a 2D body that a rope can bend round: a box's four vertices and a
// chain's convex vertices (a hollow cannot catch a rope). Each is given pushed a small
// offset out of the body along its outward bisector, so that a rope line through it
// clears both faces that meet there:
//   box     along the diagonal, local vertex v moved by offset v / |v|
//   chain   along n_in + n_out, the mean direction of the two faces' outward normals
//           (past the tip for a spike that turns right back)

#include <Eigen/Core>

#include "physics/body/Body.h"
#include "physics/collision/SegmentChain.h"

namespace tether {

// Calls visit(worldCorner) for each corner of the body.
template <class Visit>
void forEachConvexCorner(const Body<2>& body, double offset, Visit&& visit) {
  using Vec = Eigen::Vector2d;
  if (body.shape.type == ShapeType::Box) {
    for (int v = 0; v < 4; ++v) {
      const Vec local((v & 1) ? -body.shape.halfExtents.x() : body.shape.halfExtents.x(),
                      (v & 2) ? -body.shape.halfExtents.y() : body.shape.halfExtents.y());
      visit(body.worldPoint(local + offset * local.normalized()));
    }
  } else if (body.shape.type == ShapeType::Chain) {
    const SegmentChain& chain = *body.shape.chain;
    for (int k = 0; k < chain.segmentCount(); ++k) {
      if (!chain.convex[size_t(k)]) continue;
      Vec outward = chain.normals[size_t(chain.previousVertex[size_t(k)])] + chain.normals[size_t(k)];
      // A spike that turns right back: the faces' normals cancel, and out is past the tip.
      if (outward.norm() < 1e-6) outward = chain.vertices[size_t(k)] - chain.vertices[size_t(chain.nextVertex[size_t(k)])];
      outward.normalize();
      visit(body.worldPoint(chain.vertices[size_t(k)] + offset * outward));
    }
  }
}

}  // namespace tether
