fragmesh_add_test(test_pipeline
  SOURCES LongBoneBalanceTest.cpp PipelineTest.cpp ParametersTest.cpp ProcessMemoryTest.cpp
  LINKS fragmesh::pipeline fragmesh::phantom fragmesh::compare LABELS unit)
fragmesh_add_test(test_pipeline_realdata
  SOURCES RealDataMeshTest.cpp
  LINKS fragmesh::pipeline fragmesh::compare LABELS realdata)
