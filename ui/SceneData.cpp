#include "ui/SceneData.h"

#include "ui/Document.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <numeric>

namespace fm::ui {
namespace {

vtkSmartPointer<vtkUnsignedCharArray> colorArray(std::size_t reserve) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  colors->Allocate(vtkIdType(3 * reserve));
  return colors;
}

void addColor(vtkUnsignedCharArray* colors, const QColor& c) {
  const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()),
                                static_cast<unsigned char>(c.green()),
                                static_cast<unsigned char>(c.blue())};
  colors->InsertNextTypedTuple(rgb);
}

vtkSmartPointer<vtkPoints> pointsOf(const PointCloud& cloud) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.points[i].position;
    points->SetPoint(vtkIdType(i), p.x(), p.y(), p.z());
  }
  return points;
}

vtkSmartPointer<vtkPolyData> polyData(vtkPoints* points, vtkCellArray* polys,
                                      vtkUnsignedCharArray* colors) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetCellData()->SetScalars(colors);
  return data;
}

void addTriangle(vtkCellArray* polys, const Triangle& t) {
  const vtkIdType ids[3] = {vtkIdType(t[0]), vtkIdType(t[1]), vtkIdType(t[2])};
  polys->InsertNextCell(3, ids);
}

/// Appends the four faces of node's enveloping tetrahedron, outward.
void addTetrahedron(vtkPoints* points, vtkCellArray* polys, vtkUnsignedCharArray* colors,
                    const TetraNode& node, const QColor& color) {
  const auto v = node.envelope.vertices();
  const vtkIdType base = points->GetNumberOfPoints();
  for (const Vec3& p : v) points->InsertNextPoint(p.x(), p.y(), p.z());
  static constexpr vtkIdType kFaces[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  for (const auto& f : kFaces) {
    const vtkIdType ids[3] = {base + f[0], base + f[1], base + f[2]};
    polys->InsertNextCell(3, ids);
    addColor(colors, color);
  }
}

}  // namespace

QColor coneColor(NodeId node) {
  return paletteColor(std::size_t(node) * 7 + 3);
}

vtkSmartPointer<vtkPolyData> pointsByLeaf(const FragmentMesher& piece) {
  const PointCloud& cloud = piece.cloud();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const vtkIdType id = vtkIdType(i);
    verts->InsertNextCell(1, &id);
    addColor(colors, coneColor(piece.tree().leafOf(PointId(i))));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(pointsOf(cloud));
  data->SetVerts(verts);
  data->GetPointData()->SetScalars(colors);
  return data;
}

vtkSmartPointer<vtkPolyData> conesAtLevel(const TetraTree& tree, int level) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(0);
  for (NodeId id : tree.levelCut(level)) {
    const TetraNode& node = tree.node(id);
    if (!node.isCone() || node.pointCount() == 0 || node.envelope.height <= 0) continue;
    addTetrahedron(points, polys, colors, node, coneColor(id));
  }
  return polyData(points, polys, colors);
}

vtkSmartPointer<vtkPolyData> coneTetrahedron(const TetraTree& tree, NodeId id) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(4);
  const TetraNode& node = tree.node(id);
  if (node.isCone()) addTetrahedron(points, polys, colors, node, QColor(255, 255, 80));
  return polyData(points, polys, colors);
}

vtkSmartPointer<vtkPolyData> patchTriangles(const FragmentMesher& piece) {
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(0);
  for (const LeafPatches& leaf : piece.patches()) {
    const QColor color = coneColor(leaf.leaf);
    for (const Patch& patch : leaf.patches) {
      for (const Triangle& t : patch.triangles) {
        addTriangle(polys, t);
        addColor(colors, color);
      }
    }
  }
  return polyData(pointsOf(piece.cloud()), polys, colors);
}

vtkSmartPointer<vtkPolyData> soupTriangles(const PointCloud& cloud, const TriangleSoup& soup,
                                           std::span<const std::size_t> which, const QColor& color,
                                           bool byCone) {
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(which.size());
  for (std::size_t t : which) {
    addTriangle(polys, soup.triangles[t]);
    const int cone = t < soup.cone.size() ? soup.cone[t] : -1;
    addColor(colors, byCone && cone >= 0 ? coneColor(NodeId(cone)) : color);
  }
  return polyData(pointsOf(cloud), polys, colors);
}

vtkSmartPointer<vtkPolyData> soupRange(const PointCloud& cloud, const TriangleSoup& soup,
                                       std::size_t begin, std::size_t end,
                                       std::size_t highlightBegin, const QColor& color,
                                       const QColor& highlight) {
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  end = std::min(end, soup.size());
  auto colors = colorArray(end > begin ? end - begin : 0);
  for (std::size_t t = begin; t < end; ++t) {
    addTriangle(polys, soup.triangles[t]);
    addColor(colors, t >= highlightBegin ? highlight : color);
  }
  return polyData(pointsOf(cloud), polys, colors);
}

vtkSmartPointer<vtkPolyData> mcSurface(const McSurface& surface, const QColor& color) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Vec3& p : surface.positions) points->InsertNextPoint(p.x(), p.y(), p.z());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = colorArray(surface.triangles.size());
  for (const Triangle& t : surface.triangles) {
    addTriangle(polys, t);
    addColor(colors, color);
  }
  return polyData(points, polys, colors);
}

}  // namespace fm::ui
