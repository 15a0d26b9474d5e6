# prehensile-core-export: the grasp for other tools, as an SVG drawing and as a MuJoCo model (MJCF).
prehensile_core_layer(export
  MjcfWriter.cpp
  MjcfExport.cpp
  SvgExport.cpp
)
