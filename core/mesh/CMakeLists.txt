fragmesh_add_library(mesh
  SOURCES Predicates.cpp TriangleIntersection.cpp SelfIntersection.cpp CrossingMemo.cpp EdgeTable.cpp
          Validate.cpp MeshConversion.cpp TriangleTree.cpp Distance.cpp Export.cpp
  LINKS fragmesh::geometry OpenMeshCore TBB::tbb)
# The expansion arithmetic of the exact predicates relies on every sum and product being rounded
# on its own; a contraction into a fused multiply-add would silently break it.
set_source_files_properties(Predicates.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
