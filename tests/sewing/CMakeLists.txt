fragmesh_add_test(test_sewing
  SOURCES BoundaryLoopTest.cpp ContourStacks.cpp StepLog.cpp TriangulationTest.cpp MeshFragmentTest.cpp SewingBehaviourTest.cpp
    PhantomSewingTest.cpp
  LINKS fragmesh::sewing fragmesh::mesh fragmesh::phantom LABELS unit)
