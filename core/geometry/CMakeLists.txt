# prehensile-core-geometry: planar transforms, contact geometry, outlines and their contacts.
prehensile_core_layer(geometry
  Kinematics.cpp
  ObjectOutline.cpp
  PathOutline.cpp
  BezierClosestPoint.cpp
  EllipseClosestPoint.cpp
  ConvexDecomposition.cpp
  PlacedContacts.cpp
  OutlineContacts.cpp
  OutlineHandles.cpp
  LinkSurface.cpp
  ContactGeometry.cpp
  PlaceContact.cpp
  FingerMirror.cpp
)
