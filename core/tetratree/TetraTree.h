#pragma once
/// @file TetraTree.h
/// The live tetra-tree of one fragment's contour points (paper §2.3): 8 root cones around the
/// centroid, split adaptively in 4, every point in exactly one leaf, an enveloping tetrahedron per
/// cone. A small stateful class, because the viewer and the pipeline rebuild it when the points or
/// the options change and need a revision number to know what to redraw.
///
/// Nodes: node 0 (kRootNode) is the root, all space around the apex, no cone; its 8 children are
/// the root cones (level 1); a split cone has 4 children. Node ids follow level order, and the
/// children of a node are consecutive ids. Every node's points are one contiguous range of
/// orderedPoints(), sorted by PointId within each leaf.
#include "core/geometry/PointCloud.h"
#include "core/tetratree/EnvelopingTetrahedron.h"
#include "core/tetratree/TetraCone.h"
#include "core/tetratree/TetraFrame.h"
#include "core/tetratree/TetraTreeOptions.h"

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace fm {

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();
inline constexpr NodeId kRootNode = 0;

struct TetraNode {
  NodeId parent = kNoNode;
  NodeId firstChild = kNoNode;   ///< children are firstChild .. firstChild + childCount - 1
  int childCount = 0;            ///< 8 at the root, 4 at a split cone, 0 at a leaf
  int level = 0;                 ///< 0 the root, 1 the root cones, then +1 per split
  int childIndex = 0;            ///< position among its siblings (0..7 root cones, 0..3 otherwise)
  std::uint32_t pointBegin = 0;  ///< its points are orderedPoints()[pointBegin, pointEnd)
  std::uint32_t pointEnd = 0;
  TetraCone cone;                  ///< local frame; empty at the root
  EnvelopingTetrahedron envelope;  ///< mm, LPS; meaningless at the root

  bool isLeaf() const { return childCount == 0; }
  bool isCone() const { return level > 0; }
  std::size_t pointCount() const { return pointEnd - pointBegin; }
};

class TetraTree {
 public:
  /// A tree of no points: the root and its 8 empty root cones, revision 0.
  TetraTree();

  /// Builds the tree of `cloud` (copies the positions, so the tree can rebuild on its own).
  /// Throws InputError for options out of range. The result has revision 1.
  static TetraTree build(const PointCloud& cloud, const TetraTreeOptions& options = {});

  /// Rebuilds from new points (ids are the new cloud's); the revision increases.
  void setPoints(const PointCloud& cloud);
  /// Rebuilds with new options when they differ (then the revision increases); throws InputError
  /// (and keeps the tree) for options out of range.
  void setOptions(const TetraTreeOptions& options);
  /// Increases on every change of the tree; a viewer redraws when it differs from what it drew.
  std::uint64_t revision() const { return revision_; }

  const TetraTreeOptions& options() const { return options_; }
  const TetraFrame& frame() const { return frame_; }
  std::size_t pointCount() const { return leafOfPoint_.size(); }
  /// Deepest level of any leaf.
  int depth() const { return depth_; }

  std::span<const TetraNode> nodes() const { return nodes_; }
  const TetraNode& node(NodeId id) const { return nodes_[id]; }
  /// All point ids, permuted so that each node's points are one range.
  std::span<const PointId> orderedPoints() const { return order_; }
  /// The points of a node (all its descendants' points), O(1).
  std::span<const PointId> points(NodeId id) const {
    return std::span<const PointId>(order_).subspan(nodes_[id].pointBegin, nodes_[id].pointCount());
  }

  /// The leaf holding point `id` (< pointCount()).
  NodeId leafOf(PointId id) const { return leafOfPoint_[id]; }
  /// Nodes from the root to the leaf holding point `id`, both included.
  std::vector<NodeId> pathTo(PointId id) const;
  /// Picking: the leaf whose cone holds the LPS direction (from the apex); the zero direction
  /// goes where the tie rule sends the apex.
  NodeId leafForDirection(const Vec3& direction) const;
  /// The leaf whose cone holds the LPS position p (mm).
  NodeId leafAt(const Vec3& p) const { return leafForDirection(p - frame_.apex); }

  /// All leaves, in depth-first order (siblings together).
  std::vector<NodeId> leaves() const;
  /// Level-of-detail cut: the nodes at `level` plus the leaves shallower than it, which together
  /// partition space; in depth-first order. Level 0 is {root}.
  std::vector<NodeId> levelCut(int level) const;
  /// Children before parents, siblings in order, the root last (the sewing order).
  std::vector<NodeId> postOrder() const;
  /// The root, then level 1, level 2, ...
  std::vector<NodeId> levelOrder() const;

  /// The node across face `face` (0..2, the face opposite vertex `face`) of a cone: the cone at
  /// the same level sharing that face, or, where the tree is shallower there, the leaf holding
  /// it. Precondition: node(cone).isCone().
  NodeId faceNeighbour(NodeId cone, int face) const;
  /// The three faceNeighbour()s.
  std::array<NodeId, 3> faceNeighbours(NodeId cone) const;
  /// The leaves sharing part of a face with `leaf` (leaf adjacency), sorted by id.
  std::vector<NodeId> leafNeighbours(NodeId leaf) const;

 private:
  void rebuild();
  /// Gives node `id` its children (the root: the 8 octants) and partitions its point range.
  void split(NodeId id);
  void computeEnvelopes();
  /// The node at `maxLevel` (or the shallower leaf) holding the local direction d.
  NodeId descend(const Vec3& d, int maxLevel) const;
  void collectOnPlane(NodeId id, const Vec3& normal, std::vector<NodeId>& out) const;

  TetraTreeOptions options_;
  TetraFrame frame_;
  std::vector<Vec3> positions_;                                ///< mm, LPS, by PointId
  Eigen::Matrix3d scannerAxes_ = Eigen::Matrix3d::Identity();  ///< the cloud's grid directions
  std::vector<Vec3> local_;  ///< local-frame offsets from the apex, by PointId
  std::vector<TetraNode> nodes_;
  std::vector<PointId> order_;
  std::vector<NodeId> leafOfPoint_;
  /// Split scratch (child of each point, reordered ids), kept so a rebuild does not page-fault
  /// fresh buffers in for every node.
  std::vector<std::uint8_t> scratchChild_;
  std::vector<PointId> scratchOrder_;
  std::uint64_t revision_ = 0;
  int depth_ = 1;
};

}  // namespace fm
