#include "core/imaging/FragmentSeparation.h"

#include "core/imaging/RegionMerge.h"

#include <itkMorphologicalWatershedImageFilter.h>
#include <itkScalarConnectedComponentImageFilter.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>

namespace fm {

LabelImage::Pointer overSegmentBone(const MaskImage& mask) {
  using FloatImage = itk::Image<float, 3>;
  // Distance to the bone surface in mm, negative inside: the basins of its watershed are the
  // thick parts of the bone; necks (fracture contacts) are the ridges between them.
  auto distance = itk::SignedMaurerDistanceMapImageFilter<MaskImage, FloatImage>::New();
  distance->SetInput(&mask);
  distance->SetUseImageSpacing(true);
  distance->SetInsideIsPositive(false);
  distance->SetSquaredDistance(false);
  distance->SetBackgroundValue(0);

  auto watershed = itk::MorphologicalWatershedImageFilter<FloatImage, LabelImage>::New();
  watershed->SetInput(distance->GetOutput());
  watershed->SetLevel(kOverSegmentationDepthMm);
  watershed->SetMarkWatershedLine(false);
  watershed->SetFullyConnected(true);

  // A basin clipped by the mask can fall apart: every connected piece inside the mask becomes its
  // own region. The mask keeps the background out (it would be one huge region otherwise).
  auto pieces = itk::ScalarConnectedComponentImageFilter<LabelImage, LabelImage, MaskImage>::New();
  pieces->SetInput(watershed->GetOutput());
  pieces->SetMaskImage(&mask);
  pieces->SetDistanceThreshold(0);
  pieces->SetFullyConnected(true);
  pieces->SetBackgroundValue(0);
  pieces->Update();
  return pieces->GetOutput();
}

LabelImage::Pointer separateFragments(const MaskImage& mask, double minContact) {
  LabelImage::Pointer regions = overSegmentBone(mask);
  mergeByContact(*regions, minContact);
  return regions;
}

}  // namespace fm
