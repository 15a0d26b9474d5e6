add_executable(prehensile-core-tests
  PaperExampleTest.cpp
  AnalyzeIntoTest.cpp
  CondensedSolveTest.cpp
  ProjectFileTest.cpp
  ProjectMigrationTest.cpp
  OutlineGeometryTest.cpp
  LayoutCheckTest.cpp
  OutlineContactsTest.cpp
  ExampleLayoutTest.cpp
  ForceBalanceTest.cpp
  BalanceUnderLoadTest.cpp
  StiffnessOracleTest.cpp
  SensitivityTest.cpp
  ValidationTest.cpp
  FingerMotionTest.cpp
  ModeEnergyCurveTest.cpp
  ParameterSweepTest.cpp
  PartPathTest.cpp
  GraspQualityTest.cpp
  OutlineHandlesTest.cpp
  SafeWriteTest.cpp
  AccuracyTest.cpp
  CloseHandTest.cpp
  LoadTest.cpp
  LoadMarginTest.cpp
  FullLoadMarginTest.cpp
  ContactModelTest.cpp
  StiffSurfaceTest.cpp
  StabilityMapTest.cpp
  RigidSurfaceTest.cpp
  OptimiseTest.cpp
  EvaluateTest.cpp
  GraspPlannerTest.cpp
)
target_link_libraries(prehensile-core-tests PRIVATE prehensile-core GTest::gtest_main)
target_compile_definitions(prehensile-core-tests PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(prehensile-core-tests DISCOVERY_TIMEOUT 60)
