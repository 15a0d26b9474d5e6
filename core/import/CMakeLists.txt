# prehensile-core-import: outlines from drawings (DXF through dxflib) for import-outline.
prehensile_core_layer(import
  DxfOutline.cpp
  SplineBeziers.cpp
  DxfGroupCheck.cpp
)
# dxflib (libdxflib-dev): its headers are included as <dxflib/...> from /usr/include, so no include
# directory is added.
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
target_link_libraries(prehensile-core-import PUBLIC ${DXFLIB_LIBRARY})
