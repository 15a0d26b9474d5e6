# prehensile-core-collision: layout checks and closing the hand, on Box2D.
prehensile_core_layer(collision
  CollisionBodies.cpp
  LayoutCheck.cpp
  CloseHand.cpp
  Actuate.cpp
  ClosingShapes.cpp
  ContactMaking.cpp
  CloseHandExplain.cpp
  LayoutFindingFormat.cpp
)
# Box2D's stateless collision functions: no b2 type leaves this folder.
target_link_libraries(prehensile-core-collision PRIVATE box2d::box2d)
