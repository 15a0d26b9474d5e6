# libprehensile-core: C++20 + Eigen + a JSON library. No Qt.
add_library(prehensile-core STATIC
  geometry/Kinematics.cpp
  model/PaperExample.cpp
  geometry/ObjectOutline.cpp
  geometry/PathOutline.cpp
  geometry/BezierClosestPoint.cpp
  geometry/EllipseClosestPoint.cpp
  geometry/ConvexDecomposition.cpp
  geometry/PlacedContacts.cpp
  geometry/OutlineContacts.cpp
  mechanics/SensitivityRanking.cpp
  geometry/OutlineHandles.cpp
  geometry/LinkSurface.cpp
  geometry/ContactGeometry.cpp
  geometry/PlaceContact.cpp
  geometry/FingerMirror.cpp
  collision/CollisionBodies.cpp
  collision/LayoutCheck.cpp
  collision/CloseHand.cpp
  collision/CloseHandExplain.cpp
  collision/LayoutFindingFormat.cpp
  equilibrium/ContactWrenches.cpp
  equilibrium/LeastDistance.cpp
  equilibrium/ForceBalance.cpp
  equilibrium/ForceLimits.cpp
  model/PartPath.cpp
  model/Validation.cpp
  model/ProfileValidation.cpp
  model/Polygon.cpp
  model/PathCurve.cpp
  model/Palm.cpp
  mechanics/ContactJacobian.cpp
  mechanics/Analyze.cpp
  mechanics/AnalysisWords.cpp
  mechanics/Immobility.cpp
  mechanics/CholeskySchur.cpp
  mechanics/CondensedSolve.cpp
  mechanics/MixedSchur.cpp
  mechanics/Accuracy.cpp
  mechanics/SymmetricEigen3.cpp
  mechanics/Energy.cpp
  mechanics/Load.cpp
  mechanics/LoadedEquilibrium.cpp
  mechanics/LoadedEquilibriumSolver.cpp
  mechanics/FingerEnergyFunction.cpp
  mechanics/EnergyMinimizer.cpp
  mechanics/LargeMotionSolver.cpp
  mechanics/GraspPlacement.cpp
  mechanics/FirstOrderMotion.cpp
  mechanics/ModeEnergyCurve.cpp
  mechanics/ParameterPath.cpp
  mechanics/ParameterSweep.cpp
  mechanics/EigenvalueSign.cpp
  io/ProjectFile.cpp
  io/ProjectFileWriter.cpp
  io/ProjectMigration.cpp
  io/JsonDocument.cpp
  io/JsonReader.cpp
  io/AnalysisJson.cpp
  io/CloseHandJson.cpp
  io/FullMarginJson.cpp
  io/HintsJson.cpp
  io/SafeWrite.cpp
  quality/GraspQuality.cpp
  quality/LoadMargin.cpp
  quality/FullLoadMargin.cpp
  quality/GraspHints.cpp
  design/StabilityMap.cpp
  design/DesignPoint.cpp
  design/Optimise.cpp
  design/Evaluate.cpp
  design/HandTemplate.cpp
  design/HandTemplateSearch.cpp
  design/GraspPlanner.cpp
  design/PlanCandidate.cpp
  io/DesignJson.cpp
  io/PlanJson.cpp
  import/DxfOutline.cpp
)
add_library(Prehensile::core ALIAS prehensile-core)
target_include_directories(prehensile-core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prehensile-core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# Boost.Container's small_vector (header only): a finger's contact list in its analysis.
find_package(Boost 1.74 REQUIRED CONFIG)
target_link_libraries(prehensile-core PUBLIC Boost::headers)
# Box2D's stateless collision functions, used only inside core/collision.
find_package(box2d 2.4 REQUIRED)
target_link_libraries(prehensile-core PRIVATE box2d::box2d)
# Qhull's reentrant C library: the convex hull of the contact wrenches (quality/GraspQuality).
find_package(Qhull REQUIRED)
target_link_libraries(prehensile-core PRIVATE Qhull::qhull_r)
# std::thread: the stability map's worker threads (design/StabilityMap).
find_package(Threads REQUIRED)
target_link_libraries(prehensile-core PUBLIC Threads::Threads)
set_target_properties(prehensile-core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Position-independent for the Python module, but a static library: nothing ever interposes one
# of its functions, and saying so lets the compiler inline and specialise calls inside a file as
# it does without -fPIC (analyze() on the paper example 1.18 -> 1.08 us: README, "Speed").
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(prehensile-core PRIVATE -fno-semantic-interposition)
endif()
# NLopt: the optimiser's algorithms (design/Optimise): MMA, SLSQP, COBYLA.
find_package(NLopt REQUIRED)
target_link_libraries(prehensile-core PRIVATE NLopt::nlopt)
# dxflib (libdxflib-dev): DXF drawings for import-outline (core/import). Its headers are included
# as <dxflib/...> from /usr/include, so no include directory is added.
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
target_link_libraries(prehensile-core PUBLIC ${DXFLIB_LIBRARY})
