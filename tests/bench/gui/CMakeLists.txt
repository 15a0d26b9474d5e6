# prehensile-gui-bench: drag moves on the five-finger hand, offscreen; median and p95 per move.
set(CMAKE_AUTOMOC ON)
find_package(benchmark REQUIRED)
add_executable(prehensile-gui-bench DragBench.cpp)
target_link_libraries(prehensile-gui-bench PRIVATE prehensile-widgets benchmark::benchmark)
target_compile_definitions(prehensile-gui-bench PRIVATE PREHENSILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
