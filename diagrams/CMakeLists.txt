rcdpr_add_library(diagrams
  SOURCES closed_loop.cc diagram.cc diagram_builder.cc episode_metrics.cc
  HEADERS closed_loop.h diagram.h diagram_builder.h episode_metrics.h
  DEPENDS rcdpr::systems)
