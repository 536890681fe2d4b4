#pragma once
/// @file SceneData.h
/// The VTK geometry of each view layer, built from a piece's stage results. Every function copies
/// what it needs, so the 3D view keeps showing it while the pipeline re-runs in the worker.
/// Colours are per cell (or per point for the point layer) as RGB unsigned chars.
#include "core/compare/MarchingCubes.h"
#include "core/pipeline/FragmentMesher.h"

#include <QColor>

#include <vtkSmartPointer.h>

#include <functional>
#include <span>

class vtkPolyData;

namespace fm::ui {

/// The colour of a tetra-tree node (cones and the points, patches and triangles made in them).
QColor coneColor(NodeId node);

/// The contour points, each coloured by the leaf cone that holds it (vertex cells).
vtkSmartPointer<vtkPolyData> pointsByLeaf(const FragmentMesher& piece);

/// The enveloping tetrahedra of the non-empty cones of levelCut(level): four triangles each,
/// coloured by cone. Cones with no points (no height) are left out.
vtkSmartPointer<vtkPolyData> conesAtLevel(const TetraTree& tree, int level);

/// One enveloping tetrahedron (the picked cone's highlight).
vtkSmartPointer<vtkPolyData> coneTetrahedron(const TetraTree& tree, NodeId node);

/// Every patch triangle, coloured by its leaf.
vtkSmartPointer<vtkPolyData> patchTriangles(const FragmentMesher& piece);

/// The soup's triangles @p which over the piece's cloud, in one colour (or by cone when @p
/// byCone is set).
vtkSmartPointer<vtkPolyData> soupTriangles(const PointCloud& cloud, const TriangleSoup& soup,
                                           std::span<const std::size_t> which, const QColor& color,
                                           bool byCone = false);

/// The soup's triangles [begin, end) (the sewing replay), @p highlight for [highlightBegin, end).
vtkSmartPointer<vtkPolyData> soupRange(const PointCloud& cloud, const TriangleSoup& soup,
                                       std::size_t begin, std::size_t end,
                                       std::size_t highlightBegin, const QColor& color,
                                       const QColor& highlight);

/// A marching-cubes surface.
vtkSmartPointer<vtkPolyData> mcSurface(const McSurface& surface, const QColor& color);

}  // namespace fm::ui
