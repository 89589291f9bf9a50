rcdpr_add_library(diagrams
  SOURCES closed_loop.cc diagram.cc diagram_builder.cc
  HEADERS closed_loop.h diagram.h diagram_builder.h
  DEPENDS rcdpr::systems)
