fragmesh_add_library(geometry
  SOURCES InclusionTest.cpp PointCloud.cpp Simplify.cpp
  LINKS Eigen3::Eigen)
