# prehensile-core-io: the project file, its migrations, safe writes and the JSON reports.
prehensile_core_layer(io
  ProjectFile.cpp
  ProjectFileWriter.cpp
  ProjectMigration.cpp
  SynergyJson.cpp
  JsonDocument.cpp
  JsonReader.cpp
  AnalysisJson.cpp
  CloseHandJson.cpp
  FullMarginJson.cpp
  HintsJson.cpp
  SafeWrite.cpp
  DesignJson.cpp
  PlanJson.cpp
)
