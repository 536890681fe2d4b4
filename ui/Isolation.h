#pragma once
/// @file Isolation.h
/// Which triangles belong to a tetra-cone: the viewer's "isolate" and its picking, kept free of
/// Qt and VTK so that tests can check them against the soup directly.
#include "core/mesh/TriangleSoup.h"
#include "core/tetratree/TetraTree.h"

#include <vector>

namespace fm::ui {

/// The ancestor @p up levels above @p node (stopping at the root cones: level 1).
NodeId ancestorOf(const TetraTree& tree, NodeId node, int up);

/// True when @p node is @p ancestor or lies below it.
bool isWithin(const TetraTree& tree, NodeId node, NodeId ancestor);

/// Indices of the soup's triangles that show @p cone, in soup order: those made at @p cone or
/// below it (a patch triangle carries its leaf, a sewing triangle the node whose step made it),
/// and the seams made at its ancestors up to the root (sewing @p cone to its neighbours, the
/// caps) that have a vertex in @p cone: a vertex is a contour point, and the tree knows its
/// leaf. Without those seams an isolated cone would show gaps along its borders. Triangles with
/// no cone (-1) belong to none.
std::vector<std::size_t> trianglesOfCone(const TetraTree& tree, const TriangleSoup& soup,
                                         NodeId cone);

}  // namespace fm::ui
