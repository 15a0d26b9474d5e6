# prehensile-core-design: sweeps, maps, evaluation, optimisation, hand templates and planning.
prehensile_core_layer(design
  AnalysisReport.cpp
  ParameterSweep.cpp
  StabilityMap.cpp
  DesignPoint.cpp
  Optimise.cpp
  Evaluate.cpp
  HandTemplate.cpp
  HandTemplateSearch.cpp
  GraspPlanner.cpp
  PlanCandidate.cpp
)
# NLopt: the optimiser's and the planner's algorithms (Optimise, GraspPlanner): MMA, SLSQP, COBYLA.
target_link_libraries(prehensile-core-design PRIVATE NLopt::nlopt)
# std::thread: the worker threads of maps, evaluations and plans (WorkerThreads.h).
target_link_libraries(prehensile-core-design PUBLIC Threads::Threads)
