#include "tests/fuzz/ContourInput.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace fm::fuzz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

/// Reads the input front to back; past the end every read is 0.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool done() const { return pos_ >= bytes_.size(); }
  std::uint8_t u8() { return pos_ < bytes_.size() ? bytes_[pos_++] : 0; }
  std::int8_t i8() { return static_cast<std::int8_t>(u8()); }
  std::int16_t i16() {
    const auto lo = u8();
    return static_cast<std::int16_t>(lo | (u8() << 8));
  }
  double f64() {
    std::array<std::uint8_t, 8> raw{};
    for (auto& b : raw) b = u8();
    double v;
    std::memcpy(&v, raw.data(), sizeof v);
    return v;
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

/// Spacings (mm): plausible ones first, then the ones a broken header gives.
constexpr std::array<double, 16> kSpacing = {1.0,  0.5, 0.8,    1.5,   2.5, 0.3125, 3.0,  0.1,
                                             1e-6, 1e6, 1e-300, 1e300, 0.0, -1.0,   kNaN, kInf};

Eigen::Matrix3d directionFor(int index) {
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  switch (index) {
    case 1:  // k axis flipped (feet first): a mirrored frame
      d(2, 2) = -1;
      break;
    case 2:  // i and j swapped: mirrored in plane
      d << 0, 1, 0, 1, 0, 0, 0, 0, 1;
      break;
    case 3: {  // rotated 30 degrees about k
      const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
      d << c, -s, 0, s, c, 0, 0, 0, 1;
      break;
    }
    case 4: {  // an oblique rotation
      const double c = std::cos(0.7), s = std::sin(0.7);
      Eigen::Matrix3d rx, rz;
      rx << 1, 0, 0, 0, c, -s, 0, s, c;
      rz << c, -s, 0, s, c, 0, 0, 0, 1;
      d = rz * rx;
      break;
    }
    case 5:  // gantry tilt: the k axis sheared, not orthogonal to the slices
      d.col(2) = Vec3(0, 0.5, 1).normalized();
      break;
    case 6:  // singular: no k axis
      d.col(2).setZero();
      break;
    case 7:
      d(0, 1) = kNaN;
      break;
    default:
      break;
  }
  return d;
}

Vec3 originFor(int index) {
  switch (index) {
    case 1:
      return {-100, -200, 50};
    case 2:
      return Vec3::Constant(1e6);
    case 3:
      return Vec3::Constant(1e12);
    case 4:
      return Vec3::Constant(-1e15);
    case 5:
      return {0, kNaN, 0};
    case 6:
      return {kInf, 0, 0};
    case 7:
      return Vec3::Constant(1e-300);
    default:
      return Vec3::Zero();
  }
}

void decodeOptions(Reader& in, ContourCase& c) {
  const std::uint8_t b0 = in.u8(), b1 = in.u8(), b2 = in.u8(), b3 = in.u8(), b4 = in.u8();
  GridFrame& f = c.fragment.frame;
  const double inPlane = kSpacing[b0 & 15];
  f.spacing = Vec3(inPlane, inPlane, kSpacing[b0 >> 4]);
  f.direction = directionFor(b1 & 7);
  f.origin = originFor((b1 >> 3) & 7);

  MeshingOptions& o = c.options;
  o.tree.principalAxes = (b2 & 1) == 0;
  o.sewing.fillCaps = (b2 & 2) == 0;
  o.sewing.fallback = (b2 & 4) == 0;
  o.reclassifyIsolatedRuns = (b2 & 8) == 0;
  constexpr std::array kDepth = {7, 1, 2, 3, 4, 5, 13, 10};
  o.tree.maxDepth = kDepth[b2 >> 5];

  constexpr std::array<std::size_t, 8> kLeaf = {1500, 8, 12, 20, 40, 100, 300, 10'000'000};
  o.tree.maxLeafPoints = kLeaf[b3 & 7];
  constexpr std::array kGap = {3.0, 0.01, 0.5, 1.0, 8.0, 30.0, 1000.0, 1.5};
  o.sewing.maxGapMm = kGap[(b3 >> 3) & 7];
  constexpr std::array kRun = {2, 0, 1, 5};
  o.patch.isolatedRunMaxPoints = kRun[b3 >> 6];

  constexpr std::array kPair = {8.0, 0.01, 1.0, 2.0, 4.0, 20.0, 100.0, 1000.0};
  o.patch.maxPairMeanDistanceMm = kPair[b4 & 7];
  constexpr std::array kFinish = {2.0, 0.1, 0.5, 1.0, 1.5, 3.0, 10.0, 100.0};
  o.patch.finishFactor = kFinish[(b4 >> 3) & 7];
  constexpr std::array kCluster = {0.0, 0.5, 2.0, 20.0};
  if (b4 >> 6) o.cluster = ClusterOptions{kCluster[b4 >> 6]};
}

using Loop = std::vector<Vec2>;  // grid (i, j)

/// Outer contours of a binary image by marching squares on pixel centres, counter-clockwise with
/// the inside on the left, diagonal neighbours not joined (what the imaging stage produces).
std::vector<Loop> marchingSquares(int w, int h, const std::vector<bool>& pixels, int x0, int y0) {
  auto in = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < w && j < h && pixels[static_cast<std::size_t>(j * w + i)];
  };
  using Key = std::pair<int, int>;  // twice the grid coordinates
  std::map<Key, Key> next;
  for (int i = -1; i < w; ++i)
    for (int j = -1; j < h; ++j) {
      const std::array<Key, 4> corner{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      std::array<bool, 4> v{};
      for (int k = 0; k < 4; ++k) v[k] = in(corner[k].first, corner[k].second);
      auto mid = [&](int k) {
        const Key& a = corner[k];
        const Key& b = corner[(k + 1) % 4];
        return Key{a.first + b.first, a.second + b.second};
      };
      for (int s = 0; s < 4; ++s) {
        if (!v[s] || v[(s + 1) % 4]) continue;
        // The start side pairs with the nearest end side before it (clockwise), so an inside
        // corner is cut off alone and diagonal neighbours stay apart.
        int e = (s + 3) % 4;
        while (!(!v[e] && v[(e + 1) % 4])) e = (e + 3) % 4;
        next[mid(s)] = mid(e);
      }
    }
  std::vector<Loop> loops;
  std::set<Key> done;
  for (const auto& [start, unused] : next) {
    if (done.count(start)) continue;
    Loop loop;
    double area2 = 0;
    for (Key k = start; !done.count(k); k = next.at(k)) {
      done.insert(k);
      const Key& n = next.at(k);
      area2 += double(k.first) * n.second - double(n.first) * k.second;
      loop.emplace_back(x0 + k.first / 2.0, y0 + k.second / 2.0);
    }
    if (area2 > 0) loops.push_back(std::move(loop));  // holes run clockwise: inner, dropped
  }
  return loops;
}

Vec2 half(int i, int j) {
  return {i / 2.0, j / 2.0};
}

std::vector<Loop> readPolygon(Reader& in, double scale) {
  const int n = std::max<int>(3, in.u8());
  Loop loop;
  for (int p = 0; p < n; ++p) {
    const int i = in.i8();
    const int j = in.i8();
    loop.push_back(half(i, j) * scale);
  }
  return {loop};
}

std::vector<Loop> readChain(Reader& in) {
  constexpr std::array<std::array<int, 2>, 8> kStep = {
      {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};
  int x = in.i8(), y = in.i8();
  const int n = in.u8();
  Loop loop{half(x, y)};
  for (int s = 0; s < n; ++s) {
    const std::uint8_t b = in.u8();
    const int len = b >> 3;
    x += kStep[b & 7][0] * len;
    y += kStep[b & 7][1] * len;
    loop.push_back(half(x, y));
  }
  return {loop};
}

std::vector<Loop> readEllipse(Reader& in) {
  const int cx = in.i8(), cy = in.i8();
  const int rx = in.u8(), ry = in.u8();
  const int n = in.u8() + 3;
  Loop loop;
  for (int p = 0; p < n; ++p) {
    const double a = 2 * kPi * p / n;
    loop.push_back(half(static_cast<int>(std::lround(cx + rx * std::cos(a))),
                        static_cast<int>(std::lround(cy + ry * std::sin(a)))));
  }
  return {loop};
}

std::vector<Loop> readBitmap(Reader& in) {
  const int w = in.u8() % 16 + 1, h = in.u8() % 16 + 1;
  const int x0 = in.i8(), y0 = in.i8();
  std::vector<bool> pixels(static_cast<std::size_t>(w * h));
  std::uint8_t byte = 0;
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    if (p % 8 == 0) byte = in.u8();
    pixels[p] = (byte >> (p % 8)) & 1;
  }
  return marchingSquares(w, h, pixels, x0, y0);
}

std::vector<Loop> shifted(std::vector<Loop> loops, int dx, int dy) {
  for (Loop& l : loops)
    for (Vec2& p : l) p += half(dx, dy);
  return loops;
}

class Builder {
 public:
  explicit Builder(ContourCase& c) : c_(c) {}

  /// Adds @p loops on @p slice; false once the point or contour budget would be exceeded.
  bool add(const std::vector<Loop>& loops, int slice) {
    std::size_t n = 0;
    for (const Loop& l : loops) n += l.size();
    if (points_ + n > kMaxPoints || contours_ + loops.size() > kMaxContours) return false;
    points_ += n;
    contours_ += loops.size();
    for (const Loop& l : loops) {
      Contour contour;
      contour.slice = slice;
      contour.grid = l;
      for (const Vec2& g : l)
        contour.points.push_back(c_.fragment.frame.toPhysical(g.x(), g.y(), slice));
      c_.fragment.contours.push_back(std::move(contour));
    }
    return true;
  }

 private:
  ContourCase& c_;
  std::size_t points_ = 0, contours_ = 0;
};

}  // namespace

ContourCase decodeContourCase(std::span<const std::uint8_t> bytes) {
  Reader in(bytes);
  ContourCase c;
  c.fragment.label = 1;
  decodeOptions(in, c);
  Builder builder(c);
  int slice = -1;
  std::vector<Loop> previous;
  while (!in.done()) {
    const std::uint8_t op = in.u8();
    constexpr std::array kSliceStep = {1, 0, 2, -1, 3, -3, 8};
    const int stepCode = op >> 5;
    slice = stepCode < 7 ? slice + kSliceStep[stepCode] : in.i16();
    std::vector<Loop> loops;
    int repeat = 1, dx = 0, dy = 0;
    switch (op & 7) {
      case 0:
        loops = readBitmap(in);
        break;
      case 1:
        loops = readPolygon(in, 1.0);
        break;
      case 2:
        loops = readChain(in);
        break;
      case 3: {
        const int n = in.u8() % 32 + 3;
        Loop loop;
        for (int p = 0; p < n; ++p) {
          const double i = in.f64();
          loop.emplace_back(i, in.f64());
        }
        loops = {loop};
        break;
      }
      case 4: {
        const int sx = in.i8();
        loops = shifted(previous, sx, in.i8());
        break;
      }
      case 5:
        loops = readEllipse(in);
        break;
      case 6:
        loops = readPolygon(in, std::ldexp(1.0, in.u8() % 64));
        break;
      case 7:
        repeat = in.u8() % 32 + 1;
        dx = in.i8();
        dy = in.i8();
        loops = shifted(previous, dx, dy);
        break;
    }
    if (op & 8)
      for (Loop& l : loops) std::reverse(l.begin(), l.end());
    bool full = false;
    for (int r = 0; r < repeat && !full; ++r) {
      if (r > 0) {
        slice += 1;
        loops = shifted(loops, dx, dy);
      }
      full = !builder.add(loops, slice);
    }
    if (full) break;
    if (!loops.empty()) previous = std::move(loops);
  }
  std::stable_sort(c.fragment.contours.begin(), c.fragment.contours.end(),
                   [](const Contour& a, const Contour& b) { return a.slice < b.slice; });
  return c;
}

}  // namespace fm::fuzz
