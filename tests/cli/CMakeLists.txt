# The CLI as a user runs it: every project in projects/ against its golden analysis, exit codes,
# messages on stderr.
add_executable(prehensile-cli-tests CliTest.cpp MotionCliTest.cpp StandardOutputCliTest.cpp BatchCliTest.cpp
  MapCliTest.cpp MarginCliTest.cpp NewCliTest.cpp PlanCliTest.cpp ExportCliTest.cpp ImportOutlineCliTest.cpp
  SvgImportCliTest.cpp ActuateCliTest.cpp)
# The core only to write test projects (the grasp at every file limit); the CLI is run as a user does.
target_link_libraries(prehensile-cli-tests PRIVATE prehensile-core nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(prehensile-cli-tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(prehensile-cli-tests PRIVATE
  PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PREHENSILE_CLI="$<TARGET_FILE:prehensile-cli>")
add_dependencies(prehensile-cli-tests prehensile-cli)
gtest_discover_tests(prehensile-cli-tests DISCOVERY_TIMEOUT 60)
