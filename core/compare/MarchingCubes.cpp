#include "core/compare/MarchingCubes.h"

#include "core/imaging/Segmentation.h"
#include "core/mesh/Validate.h"

#include <vtkCellArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace fm {

McSurface marchingCubes(const PieceMask& piece, const GridFrame& frame) {
  const auto size = piece.mask->GetLargestPossibleRegion().GetSize();
  // Index space (origin 0, spacing 1), padded by one empty slice below and above so the surface
  // closes; points are mapped to mm through the grid frame afterwards (VTK 9.1 filters ignore an
  // image's direction matrix).
  vtkNew<vtkImageData> image;
  image->SetDimensions(int(size[0]), int(size[1]), int(size[2]) + 2);
  image->SetOrigin(0, 0, -1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  const std::size_t plane = size[0] * size[1];
  std::fill(dst, dst + plane * (size[2] + 2), 0);
  std::copy(piece.mask->GetBufferPointer(), piece.mask->GetBufferPointer() + plane * size[2],
            dst + plane);

  vtkNew<vtkDiscreteFlyingEdges3D> mc;
  mc->SetInputData(image);
  mc->SetValue(0, 1);
  mc->ComputeNormalsOff();
  mc->ComputeGradientsOff();
  mc->ComputeScalarsOff();
  const auto start = std::chrono::steady_clock::now();
  mc->Update();
  McSurface out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  vtkPolyData* poly = mc->GetOutput();
  out.positions.reserve(std::size_t(poly->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    out.positions.push_back(frame.toPhysical(p[0] + double(piece.offset[0]),
                                             p[1] + double(piece.offset[1]),
                                             p[2] + double(piece.offset[2])));
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell);) {
    if (cell->GetNumberOfIds() != 3) continue;
    out.triangles.push_back(
        {PointId(cell->GetId(0)), PointId(cell->GetId(1)), PointId(cell->GetId(2))});
  }
  // Orientation: flying edges' winding depends on the gradient convention; make it outward.
  if (signedVolume(out.positions, out.triangles) < 0)
    for (Triangle& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

McSurface marchingCubesOfOuterContours(const PieceMask& piece, const GridFrame& frame) {
  PieceMask filled = piece;
  filled.mask = fillHolesPerSlice(*piece.mask);
  return marchingCubes(filled, frame);
}

McComparison compareWithMarchingCubes(const PieceMask& piece, const GridFrame& frame,
                                      const SurfaceView& ours, const DistanceOptions& options) {
  const McSurface mc = marchingCubes(piece, frame);
  McComparison c;
  c.triangles = mc.triangles.size();
  c.vertices = mc.positions.size();
  c.seconds = mc.seconds;
  c.volumeMm3 = signedVolume(mc.positions, mc.triangles);
  const auto distance = [&](const McSurface& to) -> std::optional<DistanceReport> {
    if (ours.triangles.empty() || to.triangles.empty()) return std::nullopt;
    return surfaceDistance(ours, SurfaceView{to.positions, to.triangles}, options);
  };
  c.distance = distance(mc);
  PieceMask filled = piece;
  filled.mask = fillHolesPerSlice(*piece.mask);
  const McSurface outer = marchingCubes(filled, frame);
  const auto* voxels = filled.mask->GetBufferPointer();
  const std::size_t count = std::size_t(
      std::count_if(voxels, voxels + filled.mask->GetLargestPossibleRegion().GetNumberOfPixels(),
                    [](auto v) { return v != 0; }));
  c.outer.voxelVolumeMm3 = double(count) * frame.spacing.prod();
  c.outer.triangles = outer.triangles.size();
  c.outer.volumeMm3 = signedVolume(outer.positions, outer.triangles);
  c.outer.distance = distance(outer);
  return c;
}

}  // namespace fm
