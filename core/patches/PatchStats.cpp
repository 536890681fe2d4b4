#include "core/patches/PatchStats.h"

namespace fm {

void PatchStats::add(const PatchStats& o) {
  slicePairs += o.slicePairs;
  oneToOne += o.oneToOne;
  oneToTwo += o.oneToTwo;
  twoToTwo += o.twoToTwo;
  nToM += o.nToM;
  oneToOneStrips += o.oneToOneStrips;
  oneToManyStars += o.oneToManyStars;
  closedLoopStrips += o.closedLoopStrips;
  branchEnds += o.branchEnds;
  isolatedRuns += o.isolatedRuns;
  isolatedPoints += o.isolatedPoints;
  absorbedRuns += o.absorbedRuns;
  absorbedPoints += o.absorbedPoints;
  singleSlicePoints += o.singleSlicePoints;
  beyondFinishPoints += o.beyondFinishPoints;
  points += o.points;
  triangles += o.triangles;
  uncoveredPoints += o.uncoveredPoints;
  nonManifoldEdges += o.nonManifoldEdges;
  misorientedEdges += o.misorientedEdges;
  boundaryEdges += o.boundaryEdges;
  degenerateDropped += o.degenerateDropped;
  minAngles.merge(o.minAngles);
}

}  // namespace fm
