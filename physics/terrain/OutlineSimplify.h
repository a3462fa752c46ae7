#pragma once
// Fewer vertices for a traced outline: Ramer-Douglas-Peucker (Ramer 1972; Douglas and
// Peucker 1973) between the outline's corners.
//
// Between two kept vertices a and b, find the vertex of the original run farthest from
// the segment ab; if it is farther than the tolerance, keep it and do the same on both
// halves; otherwise drop the whole run. Every dropped vertex then lies within the
// tolerance of the simplified outline.
//
// Marching squares turns a slope into a staircase: flat runs and 45-degree chamfers,
// turning left and right by turns, whose steps stand off the slope by 0.45 of a cell at
// one in two and by more, up to a cell, as the runs grow longer; a tolerance of a cell
// straightens any of them. A corner of the ground is different: it turns twice the same way within a cell (the two ends of its
// chamfer), or 90 degrees or more at once. Corners are kept as they were traced, and the
// runs between them simplified, so that flat ground stays flat and a block stays square
// (the first vertex and the one farthest from it stand in for corners in a loop without
// any).

#include <Eigen/Core>

#include <vector>

namespace tether {

// loop: a closed outline in cell units, as traced. Returns the simplified loop (a subset
// of its vertices, in order), or an empty one when it collapses to fewer than three
// vertices (a speck thinner than the tolerance).
std::vector<Eigen::Vector2d> simplifyLoop(const std::vector<Eigen::Vector2d>& loop, double tolerance);

}  // namespace tether
