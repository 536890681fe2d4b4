#include "core/patches/Strip.h"

#include "core/patches/PolylineDistance.h"

#include <cassert>

namespace fm {
namespace {

class StripBuilder {
 public:
  StripBuilder(const PointCloud& cloud, std::span<const PointId> lower,
               std::span<const PointId> upper, const StripPlan& plan)
      : cloud_(cloud), a_(lower), b_(upper), plan_(plan) {}

  StripResult run() {
    i_ = plan_.lowerStart;
    j_ = plan_.upperStart;
    result_.lowerBegin = i_;
    result_.upperBegin = j_;
    fanHead();
    zip();
    fanTail();
    if (result_.triangles.empty()) {
      result_.lowerBegin = result_.lowerEnd = result_.upperBegin = result_.upperEnd = 0;
    } else {
      result_.lowerEnd = i_ + 1;
      result_.upperEnd = j_ + 1;
    }
    return std::move(result_);
  }

 private:
  double d(PointId p, PointId q) const { return distanceMm(cloud_, p, q); }
  void lowerEdge(std::size_t i, std::size_t j) {
    result_.triangles.push_back({a_[i], a_[i + 1], b_[j]});
  }
  void upperEdge(std::size_t j, std::size_t i) {
    result_.triangles.push_back({b_[j + 1], b_[j], a_[i]});
  }

  void fanHead() {
    for (std::size_t s = i_; s > 0 && d(a_[s - 1], b_[j_]) < plan_.finishLimitMm; --s) {
      lowerEdge(s - 1, j_);
      result_.lowerBegin = s - 1;
    }
    for (std::size_t t = j_; t > 0 && d(b_[t - 1], a_[i_]) < plan_.finishLimitMm; --t) {
      upperEdge(t - 1, i_);
      result_.upperBegin = t - 1;
    }
  }

  void zip() {
    while (i_ + 1 < a_.size() && j_ + 1 < b_.size()) {
      if (d(a_[i_], b_[j_ + 1]) < d(b_[j_], a_[i_ + 1])) {
        upperEdge(j_, i_);
        ++j_;
      } else {
        lowerEdge(i_, j_);
        ++i_;
      }
    }
  }

  /// Whether the tail fan may take point `next` (on the lower slice when nextIsLower) into a
  /// triangle with `apex`, the used-up side's last point.
  bool keepFanning(PointId apex, PointId next, bool nextIsLower) const {
    if (plan_.fanAll) return true;
    const double dist = d(apex, next);
    if (dist < plan_.finishLimitMm) return true;
    // Paper 2.4.2: A keeps C_j while A's end is no farther from it than B's start is.
    return plan_.nextBranchStart && nextIsLower == plan_.centreIsLower &&
           dist <= d(*plan_.nextBranchStart, next);
  }

  void fanTail() {
    if (i_ + 1 == a_.size()) {
      while (j_ + 1 < b_.size() && keepFanning(a_[i_], b_[j_ + 1], false)) {
        upperEdge(j_, i_);
        ++j_;
      }
    } else {
      while (i_ + 1 < a_.size() && keepFanning(b_[j_], a_[i_ + 1], true)) {
        lowerEdge(i_, j_);
        ++i_;
      }
    }
  }

  const PointCloud& cloud_;
  std::span<const PointId> a_, b_;
  const StripPlan& plan_;
  std::size_t i_ = 0, j_ = 0;
  StripResult result_;
};

}  // namespace

StripResult sewStrip(const PointCloud& cloud, std::span<const PointId> lower,
                     std::span<const PointId> upper, const StripPlan& plan) {
  assert(!lower.empty() && !upper.empty());
  assert(plan.lowerStart < lower.size() && plan.upperStart < upper.size());
  assert(plan.lowerStart == 0 || plan.upperStart == 0);
  return StripBuilder(cloud, lower, upper, plan).run();
}

}  // namespace fm
