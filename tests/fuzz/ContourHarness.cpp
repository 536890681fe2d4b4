#include "tests/fuzz/ContourHarness.h"

#include "core/geometry/Error.h"
#include "core/mesh/Validate.h"
#include "core/sewing/MeshFragment.h"
#include "tests/fuzz/ContourInput.h"

#include <algorithm>
#include <string>
#include <unordered_set>

namespace fm::fuzz {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InvariantViolation(what);
}

std::string str(const Triangle& t) {
  return "(" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
         ")";
}

/// What the manifold guard (core/sewing/HalfEdgeGuard.h) promises of every accepted triangle.
void checkTriangles(const PointCloud& cloud, const TriangleSoup& soup) {
  require(soup.cone.size() == soup.size() && soup.step.size() == soup.size(),
          "soup provenance arrays not aligned with its triangles");
  std::unordered_set<std::uint64_t> halfEdges;
  std::unordered_set<std::uint64_t> triples;
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const Triangle& t = soup.triangles[i];
    for (PointId v : t)
      require(v < cloud.size(), "triangle " + std::to_string(i) + " " + str(t) +
                                    " names a vertex that is no contour point (cloud has " +
                                    std::to_string(cloud.size()) + ")");
    require(t[0] != t[1] && t[1] != t[2] && t[0] != t[2],
            "triangle " + std::to_string(i) + " " + str(t) + " repeats a vertex");
    for (int e = 0; e < 3; ++e) {
      const std::uint64_t key = (std::uint64_t{t[e]} << 32) | t[(e + 1) % 3];
      require(halfEdges.insert(key).second,
              "half-edge " + std::to_string(t[e]) + " -> " + std::to_string(t[(e + 1) % 3]) +
                  " used twice (triangle " + std::to_string(i) + " " + str(t) + ")");
    }
    Triangle s = t;
    std::sort(s.begin(), s.end());
    // 21 bits per id: the decoder's point budget is far below 2^21.
    const std::uint64_t triple = (std::uint64_t{s[0]} << 42) | (std::uint64_t{s[1]} << 21) | s[2];
    require(triples.insert(triple).second,
            "triangle " + std::to_string(i) + " " + str(t) + " repeats an earlier vertex triple");
  }
}

/// The step log replays the soup (SewingResult.h) and the counts are the log's.
void checkSteps(const SewingResult& r) {
  std::size_t at = 0;
  SewingCounts fromLog;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const SewStep& step = r.steps[s];
    require(step.begin == at && step.end >= step.begin,
            "step " + std::to_string(s) + " covers [" + std::to_string(step.begin) + ", " +
                std::to_string(step.end) + "), expected to start at " + std::to_string(at));
    require(step.end <= r.soup.size(), "step " + std::to_string(s) + " ends past the soup");
    for (std::size_t t = step.begin; t < step.end; ++t)
      require(r.soup.step[t] == static_cast<int>(s),
              "triangle " + std::to_string(t) + " says step " + std::to_string(r.soup.step[t]) +
                  ", the log says " + std::to_string(s));
    const auto kind = static_cast<std::size_t>(step.kind);
    require(kind < kSewKindCount, "step " + std::to_string(s) + " has an unknown kind");
    fromLog.trianglesByKind[kind] += step.end - step.begin;
    ++fromLog.stepsByKind[kind];
    at = step.end;
  }
  require(at == r.soup.size(), "the step log covers " + std::to_string(at) + " of " +
                                   std::to_string(r.soup.size()) + " triangles");
  for (std::size_t k = 0; k < kSewKindCount; ++k) {
    const char* name = toString(static_cast<SewKind>(k));
    require(r.counts.trianglesByKind[k] == fromLog.trianglesByKind[k],
            std::string("counts say ") + std::to_string(r.counts.trianglesByKind[k]) + " " + name +
                " triangles, the log " + std::to_string(fromLog.trianglesByKind[k]));
    require(r.counts.stepsByKind[k] == fromLog.stepsByKind[k],
            std::string("counts say ") + std::to_string(r.counts.stepsByKind[k]) + " " + name +
                " steps, the log " + std::to_string(fromLog.stepsByKind[k]));
  }
}

}  // namespace

Outcome meshContourBytes(std::span<const std::uint8_t> bytes) {
  const ContourCase c = decodeContourCase(bytes);
  try {
    const PointCloud cloud = makePointCloud(c.fragment);
    const FragmentMesh mesh = meshFragment(cloud, c.options);
    const SewingResult& r = mesh.sewing;
    checkTriangles(cloud, r.soup);
    checkSteps(r);
    const MeshReport report = validate(cloud, r.soup);
    require(report.verticesOffContours == 0, "the report counts vertices off the contours");
    require(report.nonManifoldEdges == 0 && report.inconsistentEdges == 0,
            "the report counts non-manifold or inconsistent edges the guard should have refused");
    // A loop the sewing could not close is counted; an uncounted hole is a silently open mesh.
    if (c.options.sewing.fallback && r.counts.openLoops == 0)
      require(report.boundaryEdges == 0,
              std::to_string(report.boundaryEdges) +
                  " boundary edges although the sewing reports no open loop");
  } catch (const Error&) {
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

}  // namespace fm::fuzz
