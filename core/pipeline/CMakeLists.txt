fragmesh_add_library(pipeline
  SOURCES FragmentMesher.cpp Parameters.cpp Pipeline.cpp PipelineOptions.cpp ProcessMemory.cpp Stage.cpp
    StudySource.cpp
  LINKS fragmesh::imaging fragmesh::phantom fragmesh::sewing fragmesh::patches fragmesh::tetratree fragmesh::mesh
    Boost::headers)
