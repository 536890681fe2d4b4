#include "core/patches/PatchStats.h"

#include <sstream>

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
  branchEndPoints += o.branchEndPoints;
  points += o.points;
  triangles += o.triangles;
  uncoveredPoints += o.uncoveredPoints;
  nonManifoldEdges += o.nonManifoldEdges;
  misorientedEdges += o.misorientedEdges;
  boundaryEdges += o.boundaryEdges;
  nonManifoldVertices += o.nonManifoldVertices;
  overusedDropped += o.overusedDropped;
  degenerateDropped += o.degenerateDropped;
  minAngles.merge(o.minAngles);
}

std::string PatchStats::summary() const {
  std::ostringstream out;
  out << "slice pairs " << slicePairs << ": 1-1 " << oneToOne << ", 1-2 " << oneToTwo << ", 2-2 "
      << twoToTwo << ", n-m " << nToM << "\n"
      << "groups sewn: one-to-one " << oneToOneStrips << ", one-to-many " << oneToManyStars
      << ", with a closed loop " << closedLoopStrips << "\n"
      << "points " << points << ", triangles " << triangles << ", uncovered " << uncoveredPoints
      << " (beyond finish " << beyondFinishPoints << ", isolated " << isolatedPoints << " in "
      << isolatedRuns << " runs, single slice " << singleSlicePoints << ", branch end "
      << branchEndPoints << "), branch-end sides " << branchEnds << ", absorbed " << absorbedPoints
      << " points in " << absorbedRuns << " runs\n"
      << "non-manifold edges " << nonManifoldEdges << ", misoriented edges " << misorientedEdges
      << ", non-manifold vertices " << nonManifoldVertices << ", boundary edges " << boundaryEdges
      << ", dropped " << degenerateDropped << " degenerate, " << overusedDropped
      << " overusing an edge\n"
      << "min angle (deg) " << minAngles.minDeg << "; per 10 deg:";
  for (std::size_t b : minAngles.bins) out << ' ' << b;
  out << "\n";
  return out.str();
}

}  // namespace fm
