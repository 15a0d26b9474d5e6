find_package(CLI11 REQUIRED)

# prehensile-cli links the core only and needs no display.
add_executable(prehensile-cli
  cli/main.cpp
  cli/AnalyzeCommand.cpp
  cli/CheckCommand.cpp
  cli/BalanceCommand.cpp
  cli/ImportOutlineCommand.cpp
  cli/CloseCommand.cpp
  cli/ActuateCommand.cpp
  cli/NewCommand.cpp
  cli/SweepCommand.cpp
  cli/MapCommand.cpp
  cli/OptimiseCommand.cpp
  cli/PlanCommand.cpp
  cli/BatchCommand.cpp
  cli/ModeEnergyCommand.cpp
  cli/MarginCommand.cpp
  cli/ExportCommand.cpp
  cli/LineReader.cpp
  cli/Interrupt.cpp
  cli/ProgressReport.cpp
  cli/StandardOutput.cpp
)
target_link_libraries(prehensile-cli PRIVATE prehensile-core CLI11::CLI11)
install(TARGETS prehensile-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
