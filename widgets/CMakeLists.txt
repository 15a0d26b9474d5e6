# libprehensile-widgets: the editor's document, commands, canvas, panels and window (Qt6 Widgets).
set(CMAKE_AUTOMOC ON)

add_library(prehensile-widgets STATIC
  document/GraspDocument.cpp
  document/ExampleGrasps.cpp
  document/RecoveryStore.cpp
  document/AutosaveController.cpp
  document/SafeSave.cpp
  commands/AddFingerCommand.cpp
  commands/RemoveFingerCommand.cpp
  commands/AddJointCommand.cpp
  commands/RemoveJointCommand.cpp
  commands/AddContactCommand.cpp
  commands/RemoveContactCommand.cpp
  commands/ReplaceGraspCommand.cpp
  commands/BalanceForcesCommand.cpp
  commands/CloseHandCommand.cpp
  commands/DocumentCommand.cpp
  commands/ValueCommands.cpp
  commands/SnapContactCommand.cpp
  commands/ScaleInternalForceCommand.cpp
  document/LayoutChecker.cpp
  document/GraspRefPath.cpp
  script/EditScript.cpp
  script/ScriptRunner.cpp
  script/ScriptExpectations.cpp
  canvas/overlays/OverlayPainting.cpp
  canvas/overlays/LayoutOverlay.cpp
  canvas/overlays/WrenchOverlay.cpp
  canvas/overlays/SensitivityOverlay.cpp
  canvas/overlays/ModeAnimator.cpp
  canvas/overlays/ModeAnimationOverlay.cpp
  panels/SensitivityTable.cpp
  panels/ModeAnimationPanel.cpp
  panels/KappaFromOutlineBox.cpp
  panels/plots/PlotExport.cpp
  panels/plots/EigenvaluePlot.cpp
  panels/plots/MarginPlot.cpp
  panels/plots/WorkerRun.cpp
  panels/plots/SweepRunner.cpp
  panels/plots/SweepPlot.cpp
  panels/plots/MapRunner.cpp
  panels/plots/MapPlot.cpp
  panels/optimise/OptimiseRunner.cpp
  canvas/overlays/DesignPreviewOverlay.cpp
  panels/optimise/OptimisePanel.cpp
  panels/plots/ModeEnergyPlot.cpp
  panels/plots/PlotsPanel.cpp
  panels/ChecksPanel.cpp
  panels/EquilibriumPanel.cpp
  window/AnalysisViews.cpp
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
  canvas/tools/MoveCentreOfMassTool.cpp
  canvas/tools/TurnJointTool.cpp
  canvas/tools/ResizeLinkTool.cpp
  canvas/tools/SlideContactTool.cpp
  canvas/tools/SelectTool.cpp
  canvas/tools/OutlineHandleTool.cpp
  panels/ValueField.cpp
  panels/WheelGuard.cpp
  panels/ShownRefresh.cpp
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
  window/ScreenFit.cpp
  window/StatusBar.cpp
  window/UndoToolActions.cpp
  # headers with Q_OBJECT outside the .cpp's directory are found by AUTOMOC through the sources
  document/GraspDocument.h
  document/AutosaveController.h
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
  window/ScreenFit.h
  window/StatusBar.h
  window/UndoToolActions.h
  document/LayoutChecker.h
  canvas/overlays/CanvasOverlay.h
  canvas/overlays/LayoutOverlay.h
  canvas/overlays/WrenchOverlay.h
  canvas/overlays/SensitivityOverlay.h
  canvas/overlays/ModeAnimator.h
  canvas/overlays/ModeAnimationOverlay.h
  panels/SensitivityTable.h
  panels/ModeAnimationPanel.h
  panels/KappaFromOutlineBox.h
  panels/plots/EigenvaluePlot.h
  panels/plots/MarginPlot.h
  panels/plots/WorkerRun.h
  panels/plots/SweepRunner.h
  panels/plots/SweepPlot.h
  panels/plots/MapRunner.h
  panels/plots/MapPlot.h
  panels/plots/ModeEnergyPlot.h
  panels/plots/PlotsPanel.h
  panels/ChecksPanel.h
  panels/EquilibriumPanel.h
  window/AnalysisViews.h
)
add_library(Prehensile::widgets ALIAS prehensile-widgets)
target_include_directories(prehensile-widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prehensile-widgets PUBLIC prehensile-core Qt6::Widgets)
# Plots (QCustomPlot, Qt6 build) and their SVG and PDF export.
target_link_libraries(prehensile-widgets PUBLIC QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport Qt6::Svg)
# Where the examples are, relative to the executable: bin/ -> share/prehensile/projects installed,
# app/gui/ -> the build tree's share/prehensile/projects (a link to the sources' projects/).
target_compile_definitions(prehensile-widgets PRIVATE PREHENSILE_DATA_SUBDIR="${PREHENSILE_DATA_SUBDIR}")
