# prehensile-core-import: outlines from drawings (DXF through dxflib, SVG through SVG++ over
# libxml2) for import-outline.
prehensile_core_layer(import
  DxfOutline.cpp
  OutlineImport.cpp
  SvgOutline.cpp
  SvgUnits.cpp
  SplineBeziers.cpp
  DxfGroupCheck.cpp
)
# dxflib (libdxflib-dev): its headers are included as <dxflib/...> from /usr/include, so no include
# directory is added.
find_library(DXFLIB_LIBRARY dxflib REQUIRED)
# SVG++ (libsvgpp-dev) is header-only on Boost (libboost-dev); its XML policy here is libxml2's.
find_package(LibXml2 REQUIRED)
find_path(SVGPP_INCLUDE_DIR svgpp/svgpp.hpp REQUIRED)
target_include_directories(prehensile-core-import PRIVATE ${SVGPP_INCLUDE_DIR})
target_link_libraries(prehensile-core-import PUBLIC ${DXFLIB_LIBRARY} PRIVATE LibXml2::LibXml2)
