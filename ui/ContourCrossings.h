#pragma once
/// @file ContourCrossings.h
/// What the coronal and sagittal slice views draw of the contours. Contours lie on axial slices,
/// so a coronal plane (j = const) or a sagittal plane (i = const) meets each of them in isolated
/// points: where a contour edge crosses the plane. Those points are exactly the contour's trace
/// on the view (no interpolation between slices, which is the mesher's job, not the viewer's).
/// Free of Qt, so tests check it on hand-made contours.
#include "core/geometry/Contours.h"

#include <span>
#include <vector>

namespace fm::ui {

enum class CutPlane { Coronal, Sagittal };

/// A contour's crossing of a cut plane.
struct PlaneCrossing {
  double u =
      0;  ///< continuous grid index along the view's horizontal axis: i (coronal), j (sagittal)
  int slice = 0;  ///< the contour's axial slice k (the view's vertical axis)
};

/// The points where the closed polylines @p contours (grid coordinates) cross the plane
/// j = @p position (coronal) or i = @p position (sagittal). An edge crosses when its ends lie on
/// either side, a vertex on the plane counting as the far side, so a polyline passing through a
/// vertex on the plane crosses once there and an edge lying in the plane adds nothing.
std::vector<PlaneCrossing> planeCrossings(std::span<const Contour> contours, CutPlane plane,
                                          double position);

}  // namespace fm::ui
