# The diagrams: Diagram (a System of systems) and DiagramBuilder, with GraphViz export.
rcdpr_add_library(diagrams
  SOURCES diagram.cc diagram_builder.cc
  HEADERS diagram.h diagram_builder.h
  DEPENDS rcdpr::systems)
