# The only ITK user in core. Split over several files: one ITK-heavy translation unit takes
# ~30 s to compile, and -j2 should stay busy.
find_package(ITK REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIOGDCM ITKIONIFTI ITKIONRRD ITKIOMeta
  ITKThresholding ITKLabelMap ITKConnectedComponents ITKDistanceMap ITKWatersheds
  ITKMathematicalMorphology ITKPath ITKImageGrid ITKImageIntensity)
find_package(ZLIB REQUIRED)  # the volume files' own checks (FileChecks.h)
fragmesh_add_library(imaging
  SOURCES ContourExtraction.cpp DicomSeriesReader.cpp FileChecks.cpp FragmentSeparation.cpp GridConversion.cpp
          ImageIO.cpp ImageWrite.cpp MemoryGuard.cpp RegionMerge.cpp Segmentation.cpp
  LINKS fragmesh::geometry ${ITK_LIBRARIES} ZLIB::ZLIB)
target_include_directories(fragmesh_imaging SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
