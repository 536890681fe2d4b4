#include "ImageCompare.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace fm::ui::test {

ImageDifference compareImages(const QImage& a0, const QImage& b0) {
  ImageDifference d;
  if (a0.size() != b0.size() || a0.isNull()) return d;
  const QImage a = a0.convertToFormat(QImage::Format_RGB888);
  const QImage b = b0.convertToFormat(QImage::Format_RGB888);
  double sum = 0;
  for (int y = 0; y < a.height(); ++y) {
    const uchar* pa = a.constScanLine(y);
    const uchar* pb = b.constScanLine(y);
    for (int x = 0; x < 3 * a.width(); ++x) sum += std::abs(int(pa[x]) - int(pb[x]));
  }
  d.meanAbs = sum / (255.0 * 3.0 * a.width() * a.height());

  // SSIM over 8x8 windows of luminance (the usual constants for 8-bit data).
  const QImage la = a.convertToFormat(QImage::Format_Grayscale8);
  const QImage lb = b.convertToFormat(QImage::Format_Grayscale8);
  constexpr double c1 = 6.5025, c2 = 58.5225;
  double ssim = 0;
  int windows = 0;
  for (int y0 = 0; y0 + 8 <= la.height(); y0 += 8) {
    for (int x0 = 0; x0 + 8 <= la.width(); x0 += 8) {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int y = y0; y < y0 + 8; ++y)
        for (int x = x0; x < x0 + 8; ++x)
          ma += la.constScanLine(y)[x], mb += lb.constScanLine(y)[x];
      ma /= 64, mb /= 64;
      for (int y = y0; y < y0 + 8; ++y) {
        for (int x = x0; x < x0 + 8; ++x) {
          const double da = la.constScanLine(y)[x] - ma, db = lb.constScanLine(y)[x] - mb;
          va += da * da, vb += db * db, cov += da * db;
        }
      }
      va /= 63, vb /= 63, cov /= 63;
      ssim += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  d.dssim = windows ? (1 - ssim / windows) / 2 : 1;
  return d;
}

QString checkAgainstBaseline(const QImage& image, const QString& name, double maxDssim,
                             double maxMeanAbs) {
  const QString baseline = QString(FRAGMESH_BASELINE_DIR) + "/" + name + ".png";
  if (qEnvironmentVariable("FRAGMESH_UPDATE_BASELINES") == "1") {
    QDir().mkpath(FRAGMESH_BASELINE_DIR);
    image.save(baseline);
    return {};
  }
  const QString actual = QString(FRAGMESH_TEST_BINARY_DIR) + "/" + name + ".png";
  const QImage expected(baseline);
  if (expected.isNull()) {
    image.save(actual);
    return "no baseline " + baseline + "; the new image is " + actual +
           " (FRAGMESH_UPDATE_BASELINES=1 writes the baseline)";
  }
  const ImageDifference d = compareImages(image, expected);
  if (d.dssim <= maxDssim && d.meanAbs <= maxMeanAbs) return {};
  image.save(actual);
  return QString("%1 differs from %2: dssim %3 (max %4), mean abs %5 (max %6); new image %7")
      .arg(name, baseline)
      .arg(d.dssim)
      .arg(maxDssim)
      .arg(d.meanAbs)
      .arg(maxMeanAbs)
      .arg(actual);
}

}  // namespace fm::ui::test
