fragmesh_add_test(test_cli SOURCES CliTest.cpp MalformedInputTest.cpp LINKS nlohmann_json::nlohmann_json LABELS unit)
target_compile_definitions(test_cli PRIVATE FRAGMESH_CLI="$<TARGET_FILE:fragmesh-cli>")
add_dependencies(test_cli fragmesh-cli)
