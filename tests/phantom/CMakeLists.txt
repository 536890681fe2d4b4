fragmesh_add_test(test_phantom
  SOURCES PhantomKindTest.cpp RandomTest.cpp NoiseTest.cpp ShapesTest.cpp PhantomTest.cpp
          PhantomTopologyTest.cpp
  LINKS fragmesh::phantom LABELS unit)
