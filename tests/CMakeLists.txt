find_package(GTest REQUIRED)
include(GoogleTest)
include(${CMAKE_CURRENT_SOURCE_DIR}/support/CMakeLists.txt)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(tools)
add_subdirectory(structure)
if(PREHENSILE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PREHENSILE_BUILD_GUI)
  add_subdirectory(widgets)
  if(PREHENSILE_BUILD_BENCHMARKS)
    add_subdirectory(bench/gui)
  endif()
endif()

# The .deb: built with CPack, unpacked into a scratch root and used (tests/package/check-package.sh).
if(PREHENSILE_BUILD_GUI)
  add_test(NAME package.deb
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/check-package.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.deb PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The tree is clang-formatted (.clang-format): CI fails on any file clang-format would change.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME format.clang-format COMMAND bash ${PROJECT_SOURCE_DIR}/tests/format/check-format.sh ${PROJECT_SOURCE_DIR} ${CLANG_FORMAT})
