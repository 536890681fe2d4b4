fragmesh_add_test(test_tetratree
  SOURCES ExactSignTest.cpp TetraConeTest.cpp TetraFrameTest.cpp TetraTreeTest.cpp
          LongBoneBalanceTest.cpp
          EuclideanClustersTest.cpp
  LINKS fragmesh::tetratree LABELS unit)

if(FRAGMESH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_tetratree bench_tetratree.cpp)
  target_link_libraries(bench_tetratree PRIVATE fragmesh::tetratree benchmark::benchmark)
  target_include_directories(bench_tetratree PRIVATE ${PROJECT_SOURCE_DIR})
  fragmesh_configure_target(bench_tetratree)
endif()
