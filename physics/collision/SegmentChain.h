#pragma once
// A chain shape (2D): closed loops of straight segments, the outline of static ground
// such as a traced terrain. Vertex k starts segment k, which ends at the next vertex of
// its loop. Solid is on the left of every directed segment and air on its right, so the
// outward normal of a segment from a to b is
//   n = (e_y, -e_x) / |e|,   e = b - a,
// and the outside of a piece of ground runs counter-clockwise, a hole in it clockwise.
// Contacts and ray casts are one-sided: they meet a segment only from the air.
//
// A vertex where the outline turns left, cross(e_in, e_out) > 0, is a convex corner of
// the ground: where a circle can touch the vertex itself rather than a segment, and what
// a rope wraps round. A right turn is a concave corner (a hollow), which neither does.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace tether {

struct SegmentChain {
  std::vector<Eigen::Vector2d> vertices;  // body frame
  std::vector<int> nextVertex;            // the end of segment k
  std::vector<int> previousVertex;        // the start of the segment that ends at vertex k
  std::vector<Eigen::Vector2d> normals;   // of segment k: unit, into the air
  std::vector<std::uint8_t> convex;       // vertex k is a convex corner
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();  // bounding box, body frame
  int loopCount = 0;

  int segmentCount() const { return int(vertices.size()); }
  const Eigen::Vector2d& segmentStart(int k) const { return vertices[size_t(k)]; }
  const Eigen::Vector2d& segmentEnd(int k) const { return vertices[size_t(nextVertex[size_t(k)])]; }

  // Each loop's vertices in order, solid on the left; loops of fewer than 3 vertices or
  // with a repeated vertex in a row are left out.
  static std::shared_ptr<const SegmentChain> fromLoops(const std::vector<std::vector<Eigen::Vector2d>>& loops);
};

}  // namespace tether
