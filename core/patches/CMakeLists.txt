fragmesh_add_library(patches
  SOURCES Branching.cpp IsolatedRuns.cpp OneToOne.cpp Pairing.cpp Patch.cpp PatchOptions.cpp
    PatchStats.cpp PolylineDistance.cpp Polylines.cpp Strip.cpp TriangleSetCheck.cpp
  LINKS fragmesh::geometry fragmesh::mesh)
