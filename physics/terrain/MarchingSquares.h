#pragma once
// The outline of a bitmap's solid cells by marching squares (Lorensen and Cline's
// marching cubes, 1987, in two dimensions).
//
// The samples are the cell centres, (i + 1/2, j + 1/2) in cell units, and everything
// outside the bitmap is air. Each square between four neighbouring samples is crossed by
// the outline where a side joins a solid sample to an air one, at the side's midpoint;
// so a straight run of solid cells has its outline exactly on the cells' boundary, and a
// corner is cut by a 45-degree chamfer through the two nearest midpoints.
//
// Going round a square counter-clockwise, a side from solid to air is where the outline
// leaves it ("out") and a side from air to solid where it enters ("in"). Each out is
// joined to the next crossing round the square, which keeps the solid on the left of
// every directed segment. A square with two solid corners diagonally opposite (a saddle)
// has four crossings; this rule joins the two solid cells through the middle (diagonal
// neighbours are one piece of ground).
//
// The loops come back closed (the last vertex joins the first), with collinear vertices
// merged, in cell units (multiples of 1/2), solid on the left: the outside of a piece of
// ground runs counter-clockwise, a hole in it clockwise. Loops are in the order of their
// first vertex found scanning the bitmap's crossing points from the bottom row up.

#include <Eigen/Core>

#include <vector>

#include "physics/terrain/TerrainBitmap.h"

namespace tether {

std::vector<std::vector<Eigen::Vector2d>> traceOutlines(const TerrainBitmap& bitmap);

}  // namespace tether
