# The layers of core/ and widgets/ (.ci/layers.txt): the include graph by folder has no back-edge,
# the check finds one where there is one, and the core's per-folder targets refuse to compile an
# include of a folder above (a probe compiled with the include path of prehensile-core-mechanics).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_package(Boost 1.74 REQUIRED CONFIG)

add_test(NAME layers.include-graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-layers ${PROJECT_SOURCE_DIR})

add_test(NAME layers.check-finds-back-edge
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-layers ${CMAKE_CURRENT_SOURCE_DIR}/backedge)
set_tests_properties(layers.check-finds-back-edge PROPERTIES WILL_FAIL TRUE)
# The edge named with its line, and it alone: the other way (high includes low) is allowed.
add_test(NAME layers.check-names-back-edge
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-layers ${CMAKE_CURRENT_SOURCE_DIR}/backedge)
set_tests_properties(layers.check-names-back-edge PROPERTIES
  PASS_REGULAR_EXPRESSION "core/low/Lower.h:3: folder 'core/low' includes 'core/high' \\(layer 1 >= 0\\)[^\n]*\ncheck-layers: 1 include")

# The probes are built only by their tests: the upward one must fail, on the include itself.
prehensile_core_layer_includes(mechanics probe_includes)
foreach(probe Upward Downward)
  add_library(prehensile-layer-probe-${probe} OBJECT EXCLUDE_FROM_ALL ${probe}Include.cpp)
  target_include_directories(prehensile-layer-probe-${probe} PRIVATE ${probe_includes})
  target_link_libraries(prehensile-layer-probe-${probe} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers)
  string(TOLOWER ${probe} name)
  add_test(NAME layers.${name}-include-from-mechanics
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target prehensile-layer-probe-${probe})
  set_tests_properties(layers.${name}-include-from-mechanics PROPERTIES RESOURCE_LOCK layer-probes)
endforeach()
set_tests_properties(layers.upward-include-from-mechanics PROPERTIES
  PASS_REGULAR_EXPRESSION "quality/LoadMargin\\.h.*(No such file|not found)")

# The length limits (.ci/check-lengths): the tree keeps them, and the check finds a file of 701
# lines and a function of 151 beside one of 150 (tests/structure/long), and fails on them.
add_test(NAME lengths.tree COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-lengths ${PROJECT_SOURCE_DIR})
add_test(NAME lengths.check-fails-on-long
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-lengths ${CMAKE_CURRENT_SOURCE_DIR}/long)
set_tests_properties(lengths.check-fails-on-long PROPERTIES WILL_FAIL TRUE)
add_test(NAME lengths.check-names-long
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check-lengths ${CMAKE_CURRENT_SOURCE_DIR}/long)
set_tests_properties(lengths.check-names-long PROPERTIES PASS_REGULAR_EXPRESSION
  "core/Long.cpp: 701 lines, more than 700\ncore/Long.cpp:4: tooLong: 151 lines, more than 150\ncheck-lengths: 2 file")
