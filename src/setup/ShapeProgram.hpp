#pragma once
/// \file ShapeProgram.hpp
/// \brief Internal to setup/: the exact description of a Shape that the cell-fraction
/// evaluator (ShapeFraction.cpp) works on — a Boolean expression tree whose leaves are
/// planes (n·x <= d) and round primitives (balls and infinite circular cylinders).
/// Every Shape builds its program when it is constructed: a HalfSpace is one plane, a
/// BoxShape the intersection of its bounded faces, a ConvexPolyhedron the intersection
/// of its planes, a Sphere one ball, a Cylinder the intersection of an infinite
/// cylinder with its two end planes, a Csg the operation over its parts' programs.

#include <vector>

#include "setup/Shape.hpp"

namespace cesf::setup::detail {

/// The plane constraint n·x <= d, n a unit vector.
struct ProgramPlane {
  Point n;   ///< unit normal (points out of the region)
  double d;  ///< offset
};

/// A ball (centre c, radius r) or an infinite circular cylinder (through c along the
/// unit vector axis, radius r).
struct ProgramRound {
  bool cylinder;  ///< false: ball
  Point c;        ///< centre, or a point of the axis
  Point axis;     ///< unit axis (cylinder only)
  double r;       ///< radius > 0
};

/// A node of the expression tree.
struct ProgramNode {
  /// Leaf kinds and the three operations (Difference = first minus the union of the rest).
  enum class Kind : unsigned char { Plane, Round, Union, Intersection, Difference };
  Kind kind;  ///< what the node is
  int index;  ///< Plane/Round: index into planes/rounds; operations: first child in kids
  int count;  ///< operations: number of children (an Intersection of none is everything)
};

/// The expression tree, children stored before their parents; the root is the last node.
struct ShapeProgram {
  std::vector<ProgramNode> nodes;    ///< post-order
  std::vector<int> kids;             ///< children of the operations
  std::vector<ProgramPlane> planes;  ///< the plane leaves
  std::vector<ProgramRound> rounds;  ///< the round leaves

  /// Index of the root node.
  int root() const { return static_cast<int>(nodes.size()) - 1; }

  /// A single plane n·x <= d (n non-zero; normalized here).
  static ShapeProgram plane(const Point& n, double d);
  /// A single round leaf.
  static ShapeProgram round(const ProgramRound& r);
  /// The intersection of the given planes (empty list: everything).
  static ShapeProgram intersectionOfPlanes(const std::vector<ProgramPlane>& p);
  /// An operation over the programs of the parts.
  static ShapeProgram combine(ProgramNode::Kind op, const std::vector<const ShapeProgram*>& parts);
};

}  // namespace cesf::setup::detail
