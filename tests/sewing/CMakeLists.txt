fragmesh_add_test(test_sewing
  SOURCES ContourStacks.cpp TriangulationTest.cpp MeshFragmentTest.cpp SewingBehaviourTest.cpp
  LINKS fragmesh::sewing fragmesh::mesh LABELS unit)
