# prehensile-core-quality: grasp quality, load margins and hints.
prehensile_core_layer(quality
  GraspQuality.cpp
  LoadMargin.cpp
  FullLoadMargin.cpp
  GraspHints.cpp
)
# Qhull's reentrant C library: the convex hull of the contact wrenches (GraspQuality).
target_link_libraries(prehensile-core-quality PRIVATE Qhull::qhull_r)
