# prehensile: the desktop editor.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_executable(prehensile
  main.cpp
  ${PROJECT_SOURCE_DIR}/resources/prehensile.qrc
)
target_link_libraries(prehensile PRIVATE prehensile-widgets prehensile-core Qt6::Widgets)
target_compile_definitions(prehensile PRIVATE PREHENSILE_VERSION="${PROJECT_VERSION}")
install(TARGETS prehensile)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/projects/ DESTINATION share/prehensile/projects FILES_MATCHING PATTERN "*.json")
install(FILES ${PROJECT_SOURCE_DIR}/resources/prehensile.desktop DESTINATION share/applications)
