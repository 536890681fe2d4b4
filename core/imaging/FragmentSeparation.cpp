#include "core/imaging/FragmentSeparation.h"

#include <itkMaskImageFilter.h>
#include <itkMorphologicalWatershedImageFilter.h>
#include <itkScalarConnectedComponentImageFilter.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>

namespace fm {

LabelImage::Pointer separateFragments(const MaskImage& mask, double depthMm) {
  using FloatImage = itk::Image<float, 3>;
  // Distance to the bone surface in mm, negative inside: the basins of its watershed are the
  // thick parts of the bone; necks (fracture contacts) are the ridges between them.
  auto distance = itk::SignedMaurerDistanceMapImageFilter<MaskImage, FloatImage>::New();
  distance->SetInput(&mask);
  distance->SetUseImageSpacing(true);
  distance->SetInsideIsPositive(false);
  distance->SetSquaredDistance(false);
  distance->SetBackgroundValue(0);

  // Level = h: basins shallower than h merge into their neighbour (the h-minima transform).
  auto watershed = itk::MorphologicalWatershedImageFilter<FloatImage, LabelImage>::New();
  watershed->SetInput(distance->GetOutput());
  watershed->SetLevel(depthMm);
  watershed->SetMarkWatershedLine(false);
  watershed->SetFullyConnected(true);

  auto masked = itk::MaskImageFilter<LabelImage, MaskImage, LabelImage>::New();
  masked->SetInput(watershed->GetOutput());
  masked->SetMaskImage(&mask);

  // A basin clipped by the mask can fall apart: every connected piece becomes its own region.
  auto pieces = itk::ScalarConnectedComponentImageFilter<LabelImage, LabelImage>::New();
  pieces->SetInput(masked->GetOutput());
  pieces->SetDistanceThreshold(0);
  pieces->SetFullyConnected(true);
  pieces->SetBackgroundValue(0);
  pieces->Update();
  return pieces->GetOutput();
}

}  // namespace fm
