#include "ui/Isolation.h"

namespace fm::ui {

NodeId ancestorOf(const TetraTree& tree, NodeId node, int up) {
  for (; up > 0 && tree.node(node).level > 1; --up) node = tree.node(node).parent;
  return node;
}

bool isWithin(const TetraTree& tree, NodeId node, NodeId ancestor) {
  const int level = tree.node(ancestor).level;
  while (node != kNoNode && tree.node(node).level > level) node = tree.node(node).parent;
  return node == ancestor;
}

std::vector<std::size_t> trianglesOfCone(const TetraTree& tree, const TriangleSoup& soup,
                                         NodeId cone) {
  std::vector<bool> pointIn(tree.pointCount());
  for (PointId p = 0; p < pointIn.size(); ++p) pointIn[p] = isWithin(tree, tree.leafOf(p), cone);
  auto touches = [&](const Triangle& t) {
    for (PointId p : t)
      if (p < pointIn.size() && pointIn[p]) return true;
    return false;
  };
  std::vector<std::size_t> out;
  const std::size_t nodes = tree.nodes().size();
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const int c = t < soup.cone.size() ? soup.cone[t] : -1;
    if (c < 0 || std::size_t(c) >= nodes) continue;
    const NodeId made = NodeId(c);
    if (isWithin(tree, made, cone) || (isWithin(tree, cone, made) && touches(soup.triangles[t])))
      out.push_back(t);
  }
  return out;
}

}  // namespace fm::ui
