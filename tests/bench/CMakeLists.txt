find_package(benchmark REQUIRED)

# Core benchmarks: analyze() and the layout checks. Run: build/tests/bench/prehensile-core-bench
add_executable(prehensile-core-bench
  AnalyzeBench.cpp
  LayoutBench.cpp
  PathBench.cpp
  MotionBench.cpp
  QualityBench.cpp
  FullMarginBench.cpp
  DesignBench.cpp
  EvaluateBench.cpp
  PlanBench.cpp
  ActuateBench.cpp
  SynergyBench.cpp
)
target_include_directories(prehensile-core-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(prehensile-core-bench PRIVATE prehensile-core benchmark::benchmark benchmark::benchmark_main)
prehensile_test_source_dir(prehensile-core-bench)
