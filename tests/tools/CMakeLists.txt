# The planner's brute-force grid (not run by ctest: it takes minutes; its output is
# tests/data/planner/paper-example-grid.json, which GraspPlannerTest checks).
add_executable(prehensile-planner-grid PlannerGrid.cpp)
target_link_libraries(prehensile-planner-grid PRIVATE prehensile-core)
