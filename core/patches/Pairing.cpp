#include "core/patches/Pairing.h"

#include "core/patches/PolylineDistance.h"

#include <algorithm>
#include <cassert>
#include <tuple>

namespace fm {
namespace {

struct Link {
  double distanceMm;
  std::size_t lower, upper;
  bool operator<(const Link& o) const {
    return std::tie(distanceMm, lower, upper) < std::tie(o.distanceMm, o.lower, o.upper);
  }
};

/// Bipartite link graph over lower nodes [0, nL) and upper nodes [nL, nL + nU).
class StarForest {
 public:
  StarForest(std::size_t nLower, std::size_t nUpper)
      : nLower_(nLower), neighbours_(nLower + nUpper) {}

  std::size_t degree(std::size_t node) const { return neighbours_[node].size(); }
  void link(const Link& l) {
    neighbours_[l.lower].push_back(nLower_ + l.upper);
    neighbours_[nLower_ + l.upper].push_back(l.lower);
  }
  /// A node already linked can take one more leaf when it is a centre, or half of a pair.
  bool canBecomeCentre(std::size_t node) const {
    return degree(node) >= 2 || (degree(node) == 1 && degree(neighbours_[node][0]) == 1);
  }
  Pairing pairing() const {
    Pairing result;
    for (std::size_t node = 0; node < neighbours_.size(); ++node) {
      const bool lower = node < nLower_;
      const std::size_t index = lower ? node : node - nLower_;
      const std::size_t deg = degree(node);
      if (deg == 0) {
        (lower ? result.unpairedLower : result.unpairedUpper).push_back(index);
        continue;
      }
      const bool pairOwner = deg == 1 && degree(neighbours_[node][0]) == 1 && lower;
      if (deg < 2 && !pairOwner) continue;  // a leaf: listed by its centre
      Star star{lower, index, {}};
      for (std::size_t n : neighbours_[node]) star.leaves.push_back(lower ? n - nLower_ : n);
      std::sort(star.leaves.begin(), star.leaves.end());
      result.stars.push_back(std::move(star));
    }
    return result;
  }

 private:
  std::size_t nLower_;
  std::vector<std::vector<std::size_t>> neighbours_;
};

}  // namespace

Pairing pairPolylines(const PointCloud& cloud, std::span<const Polyline> lower,
                      std::span<const Polyline> upper, const PatchOptions& options) {
  assert(!lower.empty() && !upper.empty());
  if (lower.size() == 1 && upper.size() == 1) return Pairing{{Star{true, 0, {0}}}, {}, {}};

  std::vector<Link> links;
  for (std::size_t a = 0; a < lower.size(); ++a) {
    for (std::size_t b = 0; b < upper.size(); ++b) {
      const double d = std::min(directedMeanDistanceMm(cloud, lower[a].points, upper[b].points),
                                directedMeanDistanceMm(cloud, upper[b].points, lower[a].points));
      if (d < options.maxPairMeanDistanceMm) links.push_back(Link{d, a, b});
    }
  }
  std::sort(links.begin(), links.end());

  StarForest forest(lower.size(), upper.size());
  std::vector<bool> taken(links.size(), false);
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::size_t u = lower.size() + links[k].upper;
    if (forest.degree(links[k].lower) == 0 && forest.degree(u) == 0) {
      forest.link(links[k]);
      taken[k] = true;
    }
  }
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (taken[k]) continue;
    const std::size_t l = links[k].lower;
    const std::size_t u = lower.size() + links[k].upper;
    const bool lowerFree = forest.degree(l) == 0;
    const bool upperFree = forest.degree(u) == 0;
    if ((lowerFree && !upperFree && forest.canBecomeCentre(u)) ||
        (upperFree && !lowerFree && forest.canBecomeCentre(l))) {
      forest.link(links[k]);
    }
  }
  return forest.pairing();
}

}  // namespace fm
