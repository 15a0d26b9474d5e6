# prehensile-core-model: value types: Grasp, Finger, Joint, Link, Contact, the outline, paths and validation.
prehensile_core_layer(model
  PaperExample.cpp
  PartPath.cpp
  Validation.cpp
  JointCoupling.cpp
  JointCouplingSlice.cpp
  Synergies.cpp
  ProfileValidation.cpp
  Polygon.cpp
  PathCurve.cpp
  PathCrossing.cpp
  Palm.cpp
)
