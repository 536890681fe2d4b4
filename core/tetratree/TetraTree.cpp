#include "core/tetratree/TetraTree.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace fm {

namespace {

/// Offset, relative to the unit face-midpoint direction, used to step across a face. Much smaller
/// than the angular size of the finest cone (about (pi/2) / 2^12 rad) and much larger than
/// rounding.
constexpr double kAcrossFaceStep = 1e-7;

}  // namespace

TetraTree::TetraTree() {
  rebuild();
}

TetraTree TetraTree::build(const PointCloud& cloud, const TetraTreeOptions& options) {
  validate(options);
  TetraTree tree;
  tree.options_ = options;
  tree.setPoints(cloud);
  return tree;
}

void TetraTree::setPoints(const PointCloud& cloud) {
  positions_.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) positions_[i] = cloud.points[i].position;
  scannerAxes_ = cloud.frame.direction;
  rebuild();
  ++revision_;
}

void TetraTree::setOptions(const TetraTreeOptions& options) {
  if (options == options_) return;
  validate(options);
  options_ = options;
  rebuild();
  ++revision_;
}

void TetraTree::rebuild() {
  frame_ =
      options_.principalAxes ? principalFrame(positions_) : scannerFrame(positions_, scannerAxes_);
  const std::size_t n = positions_.size();
  local_.resize(n);
  for (std::size_t i = 0; i < n; ++i) local_[i] = frame_.toLocal(positions_[i]);
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), PointId{0});

  nodes_.assign(1, TetraNode{});
  nodes_[0].pointEnd = static_cast<std::uint32_t>(n);
  // Breadth first, so node ids come out in level order and siblings are consecutive.
  for (NodeId id = 0; id < nodes_.size(); ++id) {
    const TetraNode& node = nodes_[id];
    const bool root = id == kRootNode;
    if (root || (node.pointCount() > options_.maxLeafPoints && node.level < options_.maxDepth)) {
      split(id);
    }
  }

  depth_ = 1;
  leafOfPoint_.resize(n);
  for (NodeId id = 0; id < nodes_.size(); ++id) {
    const TetraNode& node = nodes_[id];
    if (!node.isLeaf()) continue;
    depth_ = std::max(depth_, node.level);
    for (const PointId p : points(id)) leafOfPoint_[p] = id;
  }
  computeEnvelopes();
}

void TetraTree::split(NodeId id) {
  const bool root = id == kRootNode;
  std::array<TetraCone, 8> kids;
  int count = 4;
  if (root) {
    kids = TetraCone::octants();
    count = 8;
  } else {
    const std::array<TetraCone, 4> four = nodes_[id].cone.children();
    std::copy(four.begin(), four.end(), kids.begin());
  }
  const std::array<TetraCone, 4> four{kids[0], kids[1], kids[2], kids[3]};
  auto childOf = [&](PointId p) {
    return root ? TetraCone::octantOf(local_[p]) : TetraCone::childOf(four, local_[p]);
  };

  // Stable counting sort of the node's range by child: keeps PointId order inside each child.
  const std::uint32_t begin = nodes_[id].pointBegin, end = nodes_[id].pointEnd;
  scratchChild_.resize(std::max<std::size_t>(scratchChild_.size(), end - begin));
  scratchOrder_.resize(std::max<std::size_t>(scratchOrder_.size(), end - begin));
  std::array<std::uint32_t, 9> start{};
  for (std::uint32_t i = begin; i < end; ++i) {
    const auto c = static_cast<std::uint8_t>(childOf(order_[i]));
    scratchChild_[i - begin] = c;
    ++start[c + 1];
  }
  for (int c = 0; c < count; ++c) start[c + 1] += start[c];
  std::array<std::uint32_t, 9> fill = start;
  for (std::uint32_t i = begin; i < end; ++i) {
    scratchOrder_[fill[scratchChild_[i - begin]]++] = order_[i];
  }
  std::copy(scratchOrder_.begin(), scratchOrder_.begin() + (end - begin), order_.begin() + begin);

  const NodeId first = static_cast<NodeId>(nodes_.size());
  const int level = nodes_[id].level + 1;
  for (int c = 0; c < count; ++c) {
    TetraNode child;
    child.parent = id;
    child.level = level;
    child.childIndex = c;
    child.pointBegin = begin + start[c];
    child.pointEnd = begin + start[c + 1];
    child.cone = kids[c];
    nodes_.push_back(child);  // may reallocate: no reference into nodes_ is held here
  }
  nodes_[id].firstChild = first;
  nodes_[id].childCount = count;
}

void TetraTree::computeEnvelopes() {
  // Each cone's height is the maximum over its own point range along its own axis; children
  // have other axes, so their heights cannot be reused (O(points x depth) in all).
  for (NodeId id = 1; id < nodes_.size(); ++id) {
    TetraNode& node = nodes_[id];
    const Vec3 axis = node.cone.axis();
    double height = 0.0;
    for (const PointId p : points(id)) height = std::max(height, axis.dot(local_[p]));
    node.envelope = envelopingTetrahedron(node.cone, frame_, height);
  }
  nodes_[0].envelope = EnvelopingTetrahedron{};
  nodes_[0].envelope.apex = frame_.apex;
}

std::vector<NodeId> TetraTree::pathTo(PointId id) const {
  std::vector<NodeId> path;
  for (NodeId n = leafOf(id); n != kNoNode; n = nodes_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

NodeId TetraTree::descend(const Vec3& d, int maxLevel) const {
  NodeId id = kRootNode;
  while (!nodes_[id].isLeaf() && nodes_[id].level < maxLevel) {
    const TetraNode& node = nodes_[id];
    if (id == kRootNode) {
      id = node.firstChild + static_cast<NodeId>(TetraCone::octantOf(d));
    } else {
      // TetraCone::childOf on the stored children, without copying them.
      NodeId next = node.firstChild + 3;
      for (int i = 0; i < 3; ++i) {
        if (nodes_[node.firstChild + i].cone.faceContains(i, d)) {
          next = node.firstChild + static_cast<NodeId>(i);
          break;
        }
      }
      id = next;
    }
  }
  return id;
}

NodeId TetraTree::leafForDirection(const Vec3& direction) const {
  return descend(frame_.toLocalDirection(direction), std::numeric_limits<int>::max());
}

std::vector<NodeId> TetraTree::leaves() const {
  return levelCut(std::numeric_limits<int>::max());
}

std::vector<NodeId> TetraTree::levelCut(int level) const {
  std::vector<NodeId> out;
  std::vector<NodeId> stack{kRootNode};
  while (!stack.empty()) {
    const NodeId id = stack.back();
    stack.pop_back();
    const TetraNode& node = nodes_[id];
    if (node.level == level || node.isLeaf()) {
      out.push_back(id);
      continue;
    }
    for (int c = node.childCount; c-- > 0;) stack.push_back(node.firstChild + c);
  }
  return out;
}

std::vector<NodeId> TetraTree::postOrder() const {
  std::vector<NodeId> out;
  out.reserve(nodes_.size());
  // Reverse of a pre-order that visits children last-to-first.
  std::vector<NodeId> stack{kRootNode};
  while (!stack.empty()) {
    const NodeId id = stack.back();
    stack.pop_back();
    out.push_back(id);
    const TetraNode& node = nodes_[id];
    for (int c = 0; c < node.childCount; ++c) stack.push_back(node.firstChild + c);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<NodeId> TetraTree::levelOrder() const {
  std::vector<NodeId> out(nodes_.size());
  std::iota(out.begin(), out.end(), NodeId{0});
  return out;
}

NodeId TetraTree::faceNeighbour(NodeId cone, int face) const {
  const TetraNode& node = nodes_[cone];
  assert(node.isCone());
  // A direction just across the middle of the face: inside the same-level cone on the other
  // side, since midpoint subdivision of the octahedron is conforming (shared faces are whole).
  const Vec3 a = node.cone.unitVertex((face + 1) % 3), b = node.cone.unitVertex((face + 2) % 3);
  const Vec3 across = (a + b).normalized() - kAcrossFaceStep * node.cone.faceInside(face) *
                                                 node.cone.faceNormal(face).normalized();
  return descend(across, node.level);
}

std::array<NodeId, 3> TetraTree::faceNeighbours(NodeId cone) const {
  return {faceNeighbour(cone, 0), faceNeighbour(cone, 1), faceNeighbour(cone, 2)};
}

void TetraTree::collectOnPlane(NodeId id, const Vec3& normal, std::vector<NodeId>& out) const {
  const TetraNode& node = nodes_[id];
  if (node.isLeaf()) {
    out.push_back(id);
    return;
  }
  // The plane supports the cone, so descendants touching it have a face on it, with the same
  // canonical normal bit for bit.
  for (int c = 0; c < node.childCount; ++c) {
    const TetraNode& child = nodes_[node.firstChild + c];
    for (int f = 0; f < 3; ++f) {
      if (child.cone.faceNormal(f) == normal) {
        collectOnPlane(node.firstChild + c, normal, out);
        break;
      }
    }
  }
}

std::vector<NodeId> TetraTree::leafNeighbours(NodeId leaf) const {
  std::vector<NodeId> out;
  for (int f = 0; f < 3; ++f) {
    const NodeId across = faceNeighbour(leaf, f);
    collectOnPlane(across, nodes_[leaf].cone.faceNormal(f), out);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace fm
