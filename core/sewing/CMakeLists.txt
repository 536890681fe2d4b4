fragmesh_add_library(sewing
  SOURCES BoundaryLoop.cpp ChainStrip.cpp EarClipping.cpp HalfEdgeGuard.cpp MeshFragment.cpp
    MinAreaTriangulation.cpp SewFragment.cpp SewingOptions.cpp SewingResult.cpp SlabHoles.cpp
  LINKS fragmesh::patches fragmesh::tetratree fragmesh::mesh Boost::headers)
