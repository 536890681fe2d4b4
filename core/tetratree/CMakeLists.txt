fragmesh_add_library(tetratree
  SOURCES EnvelopingTetrahedron.cpp EuclideanClusters.cpp ExactSign.cpp TetraCone.cpp
          TetraFrame.cpp TetraTree.cpp TetraTreeOptions.cpp
  LINKS fragmesh::geometry nanoflann::nanoflann)
