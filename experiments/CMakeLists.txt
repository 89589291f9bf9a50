# MPI, when found, comes first among the libraries: Debian's sequential MUMPS (under Ipopt, in
# rcdpr::optim) exports dummy MPI_Init, MPI_Comm_rank and MPI_Finalize, and the first library that
# defines a symbol is the one every caller gets.
set(experiments_mpi)
if(RCDPR_WITH_MPI)
  set(experiments_mpi MPI::MPI_CXX)
endif()
# Experiments: the controller registry (pi0-pi4 and users' own), runs on seeded references, the
# comparison and its report, the animation page, simulate/graph/compare/animate as commands of any
# program, agent training.
rcdpr_add_library(experiments
  SOURCES
    agent_environment.cc
    agent_training.cc
    animate_command.cc
    animation_page.cc
    built_in_controllers.cc
    closed_loop_log.cc
    command_line.cc
    compare_command.cc
    comparison.cc
    comparison_report.cc
    controller_registry.cc
    controller_resources.cc
    controller_run.cc
    convert_policy_command.cc
    expectations.cc
    experiment_config.cc
    experiment_main.cc
    gnuplot.cc
    graph_command.cc
    job_processes.cc
    paper_claims.cc
    policy_sets.cc
    prior_command.cc
    process_group.cc
    progress.cc
    rank_jobs.cc
    rank_work.cc
    shared_reference.cc
    shipped_files.cc
    simulate_command.cc
    slider_swap.cc
    sweep.cc
    sweep_command.cc
    sweep_eta.cc
    sweep_figure.cc
    statistics.cc
    text_format.cc
    train_command.cc
    trained_actors.cc
    training_folder.cc
    training_record.cc
    training_setting.cc
    trajectory_figure.cc
    worker_processes.cc
  HEADERS
    agent_environment.h
    agent_training.h
    animate_command.h
    animation_page.h
    built_in_controllers.h
    closed_loop_log.h
    command_line.h
    compare_command.h
    comparison.h
    comparison_report.h
    controller_registry.h
    controller_resources.h
    controller_run.h
    convert_policy_command.h
    expectations.h
    experiment_config.h
    experiment_main.h
    gnuplot.h
    graph_command.h
    job_processes.h
    paper_claims.h
    policy_sets.h
    process_group.h
    progress.h
    rank_jobs.h
    rank_work.h
    shared_reference.h
    shipped_files.h
    simulate_command.h
    slider_swap.h
    sweep.h
    sweep_eta.h
    statistics.h
    text_format.h
    trained_actors.h
    training_folder.h
    training_record.h
    training_setting.h
    trajectory_figure.h
    worker_processes.h
  DEPENDS ${experiments_mpi} rcdpr::optim rcdpr::learning)
# The MPI job a process was launched in (process_group.h): OpenMPI's, or an error when launched by
# mpirun without MPI in the build.
if(RCDPR_WITH_MPI)
  target_sources(rcdpr_experiments PRIVATE mpi_job.cc mpi_job.h)
else()
  target_sources(rcdpr_experiments PRIVATE mpi_job_unavailable.cc mpi_job.h)
endif()
# Where the shipped configurations and policies are found by default (experiments::ShippedPath).
set_source_files_properties(shipped_files.cc PROPERTIES COMPILE_DEFINITIONS
  "RCDPR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";RCDPR_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_PREFIX}/share/rcdpr\"")
# The animation page's template, styles and scripts, embedded as string_views in a header of the
# build tree (generated/experiments/animation_page_assets.h), re-made when one of them changes.
set(page_assets animation_page.html animation_page.css animation_frame_view.js animation_timelines.js animation_page.js)
list(TRANSFORM page_assets PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/experiments/animation_page_assets.h)
add_custom_command(OUTPUT ${page_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${page_header} -DNAMESPACE=rcdpr::experiments::internal
          "-DINPUTS=${page_assets}" -P ${PROJECT_SOURCE_DIR}/cmake/RcdprEmbedText.cmake
  DEPENDS ${page_assets} ${PROJECT_SOURCE_DIR}/cmake/RcdprEmbedText.cmake
  COMMENT "Embedding the animation page's template, styles and scripts"
  VERBATIM)
target_sources(rcdpr_experiments PRIVATE ${page_header})
target_include_directories(rcdpr_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
