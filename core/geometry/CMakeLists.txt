fragmesh_add_library(geometry
  SOURCES AtomicFile.cpp InclusionTest.cpp PointCloud.cpp Simplify.cpp
  LINKS Eigen3::Eigen)
