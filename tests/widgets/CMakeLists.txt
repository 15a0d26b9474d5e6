# Widget tests: QTest on the offscreen platform (no display needed).
set(CMAKE_AUTOMOC ON)

foreach(name CanvasInteractionTest UndoRestoresFileTest PropertiesTest FileRoundTripTest AnalysisViewsTest)
  add_executable(${name} ${name}.cpp WidgetTestSupport.h)
  target_link_libraries(${name} PRIVATE prehensile-widgets Qt6::Test)
  target_compile_definitions(${name} PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config"
    TIMEOUT 120)
endforeach()
