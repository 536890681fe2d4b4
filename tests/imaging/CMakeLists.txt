fragmesh_add_test(test_imaging
  SOURCES ContourExtractionTest.cpp ImageIOTest.cpp RegionMergeTest.cpp SegmentationTest.cpp
  LINKS fragmesh::imaging fragmesh::phantom LABELS unit)
fragmesh_add_test(test_imaging_realdata
  SOURCES RealDataTest.cpp
  LINKS fragmesh::imaging LABELS realdata)
