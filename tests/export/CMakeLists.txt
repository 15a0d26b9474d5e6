# The exports' own checks (docs/cli.md, "export"): the SVG drawing parsed with libxml2.
find_package(LibXml2 REQUIRED)
add_executable(prehensile-export-tests SvgExportTest.cpp)
target_link_libraries(prehensile-export-tests PRIVATE prehensile-core LibXml2::LibXml2 GTest::gtest_main)
prehensile_test_source_dir(prehensile-export-tests)
gtest_discover_tests(prehensile-export-tests DISCOVERY_TIMEOUT 60)
