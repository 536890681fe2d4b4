fragmesh_add_library(pipeline
  SOURCES FragmentMesher.cpp Parameters.cpp Pipeline.cpp PipelineOptions.cpp Stage.cpp
  LINKS fragmesh::imaging fragmesh::sewing fragmesh::patches fragmesh::tetratree fragmesh::mesh)
