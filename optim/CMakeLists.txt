find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

rcdpr_add_library(optim
  SOURCES global_slider_search.cc prior_config.cc prior_episode.cc slider_prior_block.cc slider_prior_problem.cc slider_prior_schedule.cc
    slider_prior_solver.cc slider_quality.cc warm_interior_point.cc
  HEADERS global_slider_search.h prior_config.h prior_episode.h slider_prior_block.h slider_prior_problem.h slider_prior_schedule.h
    slider_prior_solver.h slider_quality.h warm_interior_point.h
  DEPENDS rcdpr::cdpr PkgConfig::IPOPT NLopt::nlopt)
