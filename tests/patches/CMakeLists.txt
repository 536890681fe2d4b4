fragmesh_add_test(test_patches
  SOURCES SyntheticCloud.cpp PatchInvariants.cpp PolylinesTest.cpp OneToOneTest.cpp
    BranchingTest.cpp PairingTest.cpp IsolatedRunsTest.cpp ClosedContourTest.cpp PatchTest.cpp
    TriangleSetCheckTest.cpp SectorStressTest.cpp
  LINKS fragmesh::patches LABELS unit)
