# prehensile-core-equilibrium: contact wrenches and force balancing.
prehensile_core_layer(equilibrium
  ContactWrenches.cpp
  LeastDistance.cpp
  ForceBalance.cpp
  ForceLimits.cpp
)
