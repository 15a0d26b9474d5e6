# Widget tests: QTest on the offscreen platform (no display needed).
set(CMAKE_AUTOMOC ON)

foreach(name CanvasInteractionTest UndoRestoresFileTest PropertiesTest FileRoundTripTest AnalysisViewsTest OutlineEditingTest RecoveryTest RobustnessTest WindowLayoutTest OptimisePanelTest PresentationTest MarginDisplayTest FarGeometryTest ShownStateTest NewHandDialogTest PlanPanelTest VerdictModelTest ImportOutlineTest)
  add_executable(${name} ${name}.cpp WidgetTestSupport.h)
  target_link_libraries(${name} PRIVATE prehensile-widgets Qt6::Test)
  target_compile_definitions(${name} PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config"
    TIMEOUT 120)
endforeach()

# The window on four screens side by side (tests/widgets/screens.json), the offscreen platform's
# configuration.
add_executable(ScreenLayoutTest ScreenLayoutTest.cpp WidgetTestSupport.h)
target_link_libraries(ScreenLayoutTest PRIVATE prehensile-widgets Qt6::Test)
target_compile_definitions(ScreenLayoutTest PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME widgets.ScreenLayoutTest COMMAND ScreenLayoutTest)
set_tests_properties(widgets.ScreenLayoutTest PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/screens.json;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config-screens"
  TIMEOUT 120)

# The headless script mode: the application run by its shipped example scripts (each must exit
# 0), and a test of its exit statuses, outputs and messages.
add_executable(HeadlessScriptTest HeadlessScriptTest.cpp)
target_link_libraries(HeadlessScriptTest PRIVATE prehensile-widgets Qt6::Test)
target_compile_definitions(HeadlessScriptTest PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PREHENSILE_GUI_BINARY="$<TARGET_FILE:prehensile>")
add_dependencies(HeadlessScriptTest prehensile)
add_test(NAME widgets.HeadlessScriptTest COMMAND HeadlessScriptTest)
set_tests_properties(widgets.HeadlessScriptTest PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data"
  TIMEOUT 300)

file(GLOB example_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/projects/scripts/*.script.json)
foreach(script ${example_scripts})
  get_filename_component(stem ${script} NAME)
  string(REPLACE ".script.json" "" stem ${stem})
  add_test(NAME headless.${stem}
    COMMAND prehensile --headless --script ${script} --output-dir ${CMAKE_CURRENT_BINARY_DIR}/headless/${stem})
  set_tests_properties(headless.${stem} PROPERTIES
    ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data"
    TIMEOUT 120)
endforeach()

# 10,000 random edits, undos and redos per example in the whole window (docs/gui.md). QtTest's own
# watchdog (5 minutes for a test function, all its rows) is raised below ctest's limit: on a loaded
# machine the whole run took 8.5 minutes and was aborted by the watchdog, not by a failure.
add_executable(MonkeyTest MonkeyTest.cpp WidgetTestSupport.h)
target_link_libraries(MonkeyTest PRIVATE prehensile-widgets Qt6::Test)
target_compile_definitions(MonkeyTest PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME widgets.MonkeyTest COMMAND MonkeyTest)
set_tests_properties(widgets.MonkeyTest PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data;QTEST_FUNCTION_TIMEOUT=840000"
  TIMEOUT 900)

# The document fuzzer (tests/fuzz/DocumentFuzzer.cpp) replayed without libFuzzer on every input
# it found a fault with, and on the example projects (docs/fuzzing.md).
add_executable(prehensile-document-fuzz-replay ${PROJECT_SOURCE_DIR}/tests/fuzz/DocumentFuzzer.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/FuzzReplayMain.cpp)
target_link_libraries(prehensile-document-fuzz-replay PRIVATE prehensile-widgets Qt6::Test)
target_compile_definitions(prehensile-document-fuzz-replay PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME widgets.DocumentFuzzRegressions
  COMMAND prehensile-document-fuzz-replay ${PROJECT_SOURCE_DIR}/tests/data/document-fuzz-regressions
    ${PROJECT_SOURCE_DIR}/projects)
set_tests_properties(widgets.DocumentFuzzRegressions PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config"
  TIMEOUT 300)

# The editor in a real X window (Xvfb) driven by xdotool: after a dialog, the keyboard is the
# window's again (Ctrl+Z undoes without a click first).
add_test(NAME widgets.focus-after-dialog
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/focus-after-dialog.sh $<TARGET_FILE:prehensile>
          ${PROJECT_SOURCE_DIR}/projects/paper-example.grasp.json)
set_tests_properties(widgets.focus-after-dialog PROPERTIES TIMEOUT 120)

# Issue 32's walkthrough: three grasps from File > New Hand in at most 5 edits each, driven by
# xdotool in a real X window, saved and analysed by the CLI (stable, layout-valid, force-closed).
add_test(NAME widgets.new-hand-walkthrough
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/new-hand-walkthrough.sh $<TARGET_FILE:prehensile>
          $<TARGET_FILE:prehensile-cli>)
set_tests_properties(widgets.new-hand-walkthrough PROPERTIES TIMEOUT 180)
