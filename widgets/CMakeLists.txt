# libprehensile-widgets: the editor's document, commands, canvas, panels and window (Qt6 Widgets).
set(CMAKE_AUTOMOC ON)

add_library(prehensile-widgets STATIC
  document/GraspDocument.cpp
  document/ExampleGrasps.cpp
  commands/MoveFingerCommand.cpp
  commands/MoveJointCommand.cpp
  commands/ResizeLinkCommand.cpp
  commands/SlideContactCommand.cpp
  commands/MoveObjectCommand.cpp
  commands/EditContactCommand.cpp
  commands/EditJointCommand.cpp
  commands/RenameFingerCommand.cpp
  commands/AddFingerCommand.cpp
  commands/RemoveFingerCommand.cpp
  commands/AddJointCommand.cpp
  commands/RemoveJointCommand.cpp
  commands/AddContactCommand.cpp
  commands/RemoveContactCommand.cpp
  canvas/FingerItem.cpp
  canvas/ContactItem.cpp
  canvas/ObjectItem.cpp
  canvas/PalmItem.cpp
  canvas/GridItem.cpp
  canvas/CanvasPicker.cpp
  canvas/SpriteCache.cpp
  canvas/GraspCanvas.cpp
  canvas/tools/CanvasCursors.cpp
  canvas/tools/DragTool.cpp
  canvas/tools/MoveFingerTool.cpp
  canvas/tools/MoveObjectTool.cpp
  canvas/tools/TurnJointTool.cpp
  canvas/tools/ResizeLinkTool.cpp
  canvas/tools/SlideContactTool.cpp
  canvas/tools/SelectTool.cpp
  panels/ValueField.cpp
  panels/PropertyPage.cpp
  panels/ContactPage.cpp
  panels/JointPage.cpp
  panels/FingerPage.cpp
  panels/ObjectPage.cpp
  panels/PropertiesPanel.cpp
  panels/AnalysisFormat.cpp
  panels/AnalysisPanel.cpp
  window/AppTheme.cpp
  window/FileController.cpp
  window/EditController.cpp
  window/MainWindow.cpp
  # headers with Q_OBJECT outside the .cpp's directory are found by AUTOMOC through the sources
  document/GraspDocument.h
  canvas/GraspCanvas.h
  panels/ValueField.h
  panels/PropertyPage.h
  panels/ContactPage.h
  panels/JointPage.h
  panels/FingerPage.h
  panels/ObjectPage.h
  panels/PropertiesPanel.h
  panels/AnalysisPanel.h
  window/FileController.h
  window/EditController.h
  window/MainWindow.h
)
add_library(Prehensile::widgets ALIAS prehensile-widgets)
target_include_directories(prehensile-widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prehensile-widgets PUBLIC prehensile-core Qt6::Widgets)
target_compile_definitions(prehensile-widgets PRIVATE PREHENSILE_PROJECTS_DIR="${PROJECT_SOURCE_DIR}/projects")
