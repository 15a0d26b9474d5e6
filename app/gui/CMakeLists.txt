# prehensile: the desktop editor.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_executable(prehensile
  main.cpp
  ${PROJECT_SOURCE_DIR}/resources/prehensile.qrc
)
target_link_libraries(prehensile PRIVATE prehensile-widgets prehensile-core Qt6::Widgets)
target_compile_definitions(prehensile PRIVATE PREHENSILE_VERSION="${PROJECT_VERSION}")
install(TARGETS prehensile RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/prehensile.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/prehensile.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/prehensile-mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME prehensile.xml)
