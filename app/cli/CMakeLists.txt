find_package(CLI11 REQUIRED)
add_executable(fragmesh-cli main.cpp BenchCommand.cpp Commands.cpp MeshCommand.cpp ParameterFlags.cpp)
target_link_libraries(fragmesh-cli PRIVATE fragmesh::pipeline fragmesh::compare fragmesh::phantom CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(fragmesh-cli PRIVATE FRAGMESH_VERSION="${PROJECT_VERSION}")
fragmesh_configure_target(fragmesh-cli)
