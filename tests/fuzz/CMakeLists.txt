# The loading pipeline the fuzzer drives; the corpus test that runs its seeds and every
# regression without libFuzzer (docs/fuzzing.md), and the tests of the loader's limits.
add_library(prehensile-load-pipeline STATIC LoadPipeline.cpp)
target_include_directories(prehensile-load-pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prehensile-load-pipeline PUBLIC prehensile-core)

add_executable(prehensile-fuzz-corpus-tests FuzzCorpusTest.cpp HostileFileTest.cpp)
target_link_libraries(prehensile-fuzz-corpus-tests PRIVATE prehensile-load-pipeline GTest::gtest_main)
prehensile_test_source_dir(prehensile-fuzz-corpus-tests)
gtest_discover_tests(prehensile-fuzz-corpus-tests DISCOVERY_TIMEOUT 60)

# libFuzzer needs clang; the rest of the tree is built with -fsanitize=fuzzer-no-link by the
# `fuzz` preset so the loader is instrumented, and only this target links libFuzzer's main.
if(PREHENSILE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "PREHENSILE_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}, no fuzzer built")
  else()
    add_executable(prehensile-project-fuzzer ProjectLoaderFuzzer.cpp)
    target_link_libraries(prehensile-project-fuzzer PRIVATE prehensile-load-pipeline)
    target_compile_options(prehensile-project-fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(prehensile-project-fuzzer PRIVATE -fsanitize=fuzzer)
    # Any bytes as a DXF drawing through the outline import (core/import/DxfOutline.h).
    add_executable(prehensile-dxf-fuzzer DxfImportFuzzer.cpp)
    target_link_libraries(prehensile-dxf-fuzzer PRIVATE prehensile-core)
    target_compile_options(prehensile-dxf-fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(prehensile-dxf-fuzzer PRIVATE -fsanitize=fuzzer)
    # Any bytes as an SVG drawing through the outline import (core/import/SvgOutline.h).
    add_executable(prehensile-svg-fuzzer SvgImportFuzzer.cpp)
    target_link_libraries(prehensile-svg-fuzzer PRIVATE prehensile-core)
    target_compile_options(prehensile-svg-fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(prehensile-svg-fuzzer PRIVATE -fsanitize=fuzzer)
    # The editor's document under fuzzed edit scripts (the `fuzz-editor` preset builds the GUI).
    if(TARGET prehensile-widgets)
      set(CMAKE_AUTOMOC ON)
      add_executable(prehensile-document-fuzzer DocumentFuzzer.cpp)
      target_link_libraries(prehensile-document-fuzzer PRIVATE prehensile-widgets Qt6::Test)
      target_compile_definitions(prehensile-document-fuzzer PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_compile_options(prehensile-document-fuzzer PRIVATE -fsanitize=fuzzer)
      target_link_options(prehensile-document-fuzzer PRIVATE -fsanitize=fuzzer)
    endif()
  endif()
endif()
