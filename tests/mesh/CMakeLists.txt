fragmesh_add_test(test_mesh
  SOURCES ValidateTest.cpp SelfIntersectionTest.cpp CrossingMemoTest.cpp PredicatesTest.cpp ConversionTest.cpp
          DistanceTest.cpp ExportTest.cpp
  LINKS fragmesh::mesh OpenMeshCore
  LABELS unit)
