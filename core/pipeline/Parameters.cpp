#include "core/pipeline/Parameters.h"

#include "core/geometry/Error.h"

#include <array>
#include <cmath>
#include <sstream>

namespace fm {
namespace {

using K = ParameterKind;

const std::array kParameters = {
    Parameter{"segmentation.threshold_hu", "threshold", "Bone threshold", "HU",
              "voxels at or above this value are bone", Stage::Segmentation, K::Real, -1000, 4000,
              10, [](const PipelineOptions& o) { return o.segmentation.thresholdHu; },
              [](PipelineOptions& o, double v) { o.segmentation.thresholdHu = v; }},
    Parameter{"segmentation.fill_holes", "fill-holes", "Fill holes per slice", "",
              "fill enclosed holes (marrow, pores) slice by slice before finding fragments",
              Stage::Segmentation, K::Flag, 0, 1, 1,
              [](const PipelineOptions& o) { return double(o.segmentation.fillHolesPerSlice); },
              [](PipelineOptions& o, double v) { o.segmentation.fillHolesPerSlice = v != 0; }},
    Parameter{"segmentation.separation_contact", "separation", "Fragment separation", "",
              "split bone fused along fracture lines and joints: touching parts stay one fragment "
              "only where their shared boundary is at least this times (smaller volume)^(2/3); "
              "higher splits more; 0 = connected components only",
              Stage::Segmentation, K::Real, 0, 3, 0.05,
              [](const PipelineOptions& o) { return o.segmentation.separationContact; },
              [](PipelineOptions& o, double v) { o.segmentation.separationContact = v; }},
    Parameter{"segmentation.min_fragment_mm3", "min-fragment", "Smallest fragment", "mm³",
              "smaller fragments merge into the one they touch most, or are dropped",
              Stage::Segmentation, K::Real, 0, 1e7, 100,
              [](const PipelineOptions& o) { return o.segmentation.minFragmentMm3; },
              [](PipelineOptions& o, double v) { o.segmentation.minFragmentMm3 = v; }},
    Parameter{"contours.tolerance_mm", "tolerance", "Contour tolerance", "mm",
              "drop contour points within this distance of the simplified contour (kept points are "
              "original CT contour points); 0 keeps every point",
              Stage::Contours, K::Real, 0, 10, 0.05,
              [](const PipelineOptions& o) { return o.contours.simplifyToleranceMm; },
              [](PipelineOptions& o, double v) { o.contours.simplifyToleranceMm = v; }},
    Parameter{"contours.slot_depth", "slot-depth", "Slot fill depth", "voxels",
              "where a piece's mesh crosses itself over a slot one slice thin (empty on a slice, "
              "bone on both neighbours), fill the slot where it lies at least this deep inside "
              "both neighbours and mesh the piece again (its floor and ceiling share one plane); "
              "0 = off",
              Stage::Contours, K::Integer, 0, 100, 1,
              [](const PipelineOptions& o) { return double(o.contours.slotFillDepth); },
              [](PipelineOptions& o, double v) { o.contours.slotFillDepth = int(v); }},
    Parameter{"tree.max_depth", "tree-depth", "Tree depth", "levels",
              "deepest level of the tetra-tree (1 = the 8 root cones only)", Stage::Tree,
              K::Integer, 1, 13, 1,
              [](const PipelineOptions& o) { return double(o.tree.maxDepth); },
              [](PipelineOptions& o, double v) { o.tree.maxDepth = int(v); }},
    Parameter{"tree.max_leaf_points", "leaf-size", "Leaf size", "points",
              "a tetra-cone holding more contour points than this is split in 4", Stage::Tree,
              K::Integer, 8, 1e7, 100,
              [](const PipelineOptions& o) { return double(o.tree.maxLeafPoints); },
              [](PipelineOptions& o, double v) { o.tree.maxLeafPoints = std::size_t(v); }},
    Parameter{"tree.principal_axes", "principal-axes", "Principal axes", "",
              "orient the tetra-tree on the fragment's principal axes (rotation invariant); off: "
              "on the scanner axes",
              Stage::Tree, K::Flag, 0, 1, 1,
              [](const PipelineOptions& o) { return double(o.tree.principalAxes); },
              [](PipelineOptions& o, double v) { o.tree.principalAxes = v != 0; }},
    Parameter{"clusters.distance_mm", "cluster-distance", "Cluster distance", "mm",
              "points of one cone closer than this are triangulated together; 0 = 1.5 x the "
              "largest voxel step",
              Stage::Clusters, K::Real, 0, 100, 0.5,
              [](const PipelineOptions& o) { return o.clusterDistanceMm; },
              [](PipelineOptions& o, double v) { o.clusterDistanceMm = v; }},
    Parameter{"patches.isolated_run_points", "isolated-run", "Isolated run", "points",
              "runs of at most this many contour points stranded in another cone's stretch are "
              "reclassified to it; 0 = off",
              Stage::Clusters, K::Integer, 0, 1000, 1,
              [](const PipelineOptions& o) { return double(o.patches.isolatedRunMaxPoints); },
              [](PipelineOptions& o, double v) { o.patches.isolatedRunMaxPoints = int(v); }},
    Parameter{"patches.two_to_two_mm", "two-to-two", "Two-to-two threshold", "mm",
              "polylines of consecutive slices are paired only when their mean distance is below "
              "this",
              Stage::Patches, K::Real, 0.01, 1000, 0.5,
              [](const PipelineOptions& o) { return o.patches.maxPairMeanDistanceMm; },
              [](PipelineOptions& o, double v) { o.patches.maxPairMeanDistanceMm = v; }},
    Parameter{"patches.finish_factor", "finish-factor", "Finish factor", "",
              "a strip's leftover points are fanned while closer than this x the mean distance "
              "between its polylines (the paper uses 2)",
              Stage::Patches, K::Real, 0.1, 100, 0.1,
              [](const PipelineOptions& o) { return o.patches.finishFactor; },
              [](PipelineOptions& o, double v) { o.patches.finishFactor = v; }},
    Parameter{"sewing.max_gap_mm", "sewing-threshold", "Sewing threshold", "mm",
              "below the root, patches are sewn at a tree node only across gaps up to this wide; "
              "wider gaps move up a level",
              Stage::Sewing, K::Real, 0.01, 1000, 0.5,
              [](const PipelineOptions& o) { return o.sewing.maxGapMm; },
              [](PipelineOptions& o, double v) { o.sewing.maxGapMm = v; }},
    Parameter{"sewing.fill_caps", "fill-caps", "Fill caps", "",
              "close the first and last slice and every branch end by triangulating the contour",
              Stage::Sewing, K::Flag, 0, 1, 1,
              [](const PipelineOptions& o) { return double(o.sewing.fillCaps); },
              [](PipelineOptions& o, double v) { o.sewing.fillCaps = v != 0; }},
    Parameter{
        "sewing.fallback", "fallback", "Fallback closing", "",
        "close loops the hierarchy leaves open over their own vertices (counted in the report)",
        Stage::Sewing, K::Flag, 0, 1, 1,
        [](const PipelineOptions& o) { return double(o.sewing.fallback); },
        [](PipelineOptions& o, double v) { o.sewing.fallback = v != 0; }},
    Parameter{"sewing.work_per_point", "sewing-effort", "Sewing effort", "tests/point",
              "the work one piece's sewing may do, in exact triangle crossing tests per contour "
              "point; past it the loops left open are closed by the fallback and the report says "
              "the limit was reached (work_limit_reached); 0 = no limit",
              Stage::Sewing, K::Integer, 0, 1e9, 1000,
              [](const PipelineOptions& o) { return o.sewing.workPerPoint; },
              [](PipelineOptions& o, double v) { o.sewing.workPerPoint = v; }},
};

}  // namespace

std::span<const Parameter> parameters() {
  return kParameters;
}

const Parameter* findParameter(std::string_view key) {
  for (const Parameter& p : kParameters)
    if (p.key == key) return &p;
  return nullptr;
}

void setParameter(PipelineOptions& options, const Parameter& p, double value) {
  const bool integral = p.kind != ParameterKind::Real;
  if (!std::isfinite(value) || value < p.min || value > p.max ||
      (integral && value != std::floor(value))) {
    std::ostringstream msg;
    msg << p.label << " (" << p.key << ") must be " << (integral ? "an integer " : "") << "between "
        << p.min << " and " << p.max << (p.unit.empty() ? "" : " ") << p.unit << "; got " << value;
    throw InputError(msg.str());
  }
  p.set(options, value);
}

}  // namespace fm
