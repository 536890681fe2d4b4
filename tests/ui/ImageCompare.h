#pragma once
/// @file ImageCompare.h
/// Image-regression checks for the viewer (F3D style): a rendered image is compared with a PNG
/// baseline under a tolerance, so llvmpipe's last-bit differences pass and a changed picture
/// fails. On a mismatch or a missing baseline the new image is written next to the build.
#include <QImage>
#include <QString>

namespace fm::ui::test {

struct ImageDifference {
  double meanAbs = 1;  ///< mean absolute difference per channel, 0..1
  double dssim = 1;    ///< 1 - SSIM on 8x8 luminance windows, halved (0 = equal, 1 = opposite)
};

ImageDifference compareImages(const QImage& a, const QImage& b);

/// Compares @p image with baselines/<name>.png. Returns an empty string when it matches, else why
/// (and writes <build>/<name>.png). With FRAGMESH_UPDATE_BASELINES=1 it writes the baseline.
QString checkAgainstBaseline(const QImage& image, const QString& name, double maxDssim = 0.05,
                             double maxMeanAbs = 0.02);

}  // namespace fm::ui::test
