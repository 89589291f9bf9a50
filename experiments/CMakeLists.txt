# MPI, when found, comes first among the libraries: Debian's sequential MUMPS (under Ipopt, in
# rcdpr::optim) exports dummy MPI_Init, MPI_Comm_rank and MPI_Finalize, and the first library that
# defines a symbol is the one every caller gets.
set(experiments_mpi)
if(RCDPR_WITH_MPI)
  set(experiments_mpi MPI::MPI_CXX)
endif()
# Experiments: the controller registry (pi0-pi4 and users' own), runs on seeded references, the
# comparison and its report, the robustness study, the animation page, simulate/graph/compare/animate as commands of any
# program, agent training.
rcdpr_add_library(experiments
  SOURCES
    animation/animation_page.cc
    commands/animate_command.cc
    commands/command_line.cc
    commands/compare_command.cc
    commands/convert_policy_command.cc
    commands/expectations.cc
    commands/experiment_main.cc
    commands/graph_command.cc
    commands/prior_command.cc
    commands/robustness_command.cc
    commands/run_flags.cc
    commands/simulate_command.cc
    commands/sweep_command.cc
    commands/train_command.cc
    comparison/comparison.cc
    comparison/comparison_report.cc
    comparison/paper_claims.cc
    config/domain_randomization.cc
    config/experiment_config.cc
    config/learning_config.cc
    config/shipped_files.cc
    config/table_i.cc
    controllers/built_in_controllers.cc
    controllers/controller_registry.cc
    controllers/controller_resources.cc
    controllers/controller_run.cc
    controllers/policy_sets.cc
    controllers/shared_reference.cc
    controllers/slider_swap.cc
    controllers/trained_actors.cc
    imitation/imitation_training.cc
    parallel/child_process.cc
    parallel/job_processes.cc
    parallel/process_group.cc
    parallel/rank_jobs.cc
    parallel/rank_work.cc
    parallel/worker_processes.cc
    reporting/closed_loop_log.cc
    reporting/gnuplot.cc
    reporting/output_folder.cc
    reporting/progress.cc
    reporting/statistics.cc
    reporting/text_format.cc
    reporting/trajectory_figure.cc
    robustness/robustness.cc
    robustness/robustness_report.cc
    robustness/robustness_study.cc
    robustness/robustness_verdicts.cc
    training/agent_environment.cc
    training/agent_training.cc
    training/evaluation_tracking.cc
    training/initial_actor.cc
    training/randomized_environment.cc
    training/sweep.cc
    training/sweep_eta.cc
    training/sweep_figure.cc
    training/training_folder.cc
    training/training_record.cc
    training/training_run.cc
    training/training_setting.cc
  HEADERS
    animation/animation_page.h
    commands/animate_command.h
    commands/command_line.h
    commands/compare_command.h
    commands/convert_policy_command.h
    commands/expectations.h
    commands/experiment_main.h
    commands/graph_command.h
    commands/prior_command.h
    commands/robustness_command.h
    commands/run_flags.h
    commands/simulate_command.h
    commands/sweep_command.h
    commands/train_command.h
    comparison/comparison.h
    comparison/comparison_report.h
    comparison/paper_claims.h
    config/domain_randomization.h
    config/experiment_config.h
    config/learning_config.h
    config/shipped_files.h
    config/table_i.h
    controllers/built_in_controllers.h
    controllers/controller_registry.h
    controllers/controller_resources.h
    controllers/controller_run.h
    controllers/policy_sets.h
    controllers/shared_reference.h
    controllers/slider_swap.h
    controllers/trained_actors.h
    imitation/imitation_training.h
    parallel/child_process.h
    parallel/job_processes.h
    parallel/process_group.h
    parallel/rank_jobs.h
    parallel/rank_work.h
    parallel/worker_processes.h
    reporting/closed_loop_log.h
    reporting/gnuplot.h
    reporting/output_folder.h
    reporting/progress.h
    reporting/statistics.h
    reporting/text_format.h
    reporting/trajectory_figure.h
    robustness/robustness.h
    robustness/robustness_report.h
    robustness/robustness_study.h
    robustness/robustness_verdicts.h
    training/agent_environment.h
    training/agent_training.h
    training/evaluation_tracking.h
    training/initial_actor.h
    training/randomized_environment.h
    training/sweep.h
    training/sweep_eta.h
    training/sweep_figure.h
    training/training_folder.h
    training/training_record.h
    training/training_run.h
    training/training_setting.h
  DEPENDS ${experiments_mpi} rcdpr::optim rcdpr::cdpr rcdpr::learning)
# The MPI job a process was launched in (process_group.h): OpenMPI's, or an error when launched by
# mpirun without MPI in the build.
if(RCDPR_WITH_MPI)
  target_sources(rcdpr_experiments PRIVATE parallel/mpi_job.cc parallel/mpi_job.h)
else()
  target_sources(rcdpr_experiments PRIVATE parallel/mpi_job_unavailable.cc parallel/mpi_job.h)
endif()
# Where the shipped configurations and policies are found by default (experiments::ShippedPath).
set_source_files_properties(config/shipped_files.cc PROPERTIES COMPILE_DEFINITIONS
  "RCDPR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";RCDPR_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_PREFIX}/share/rcdpr\"")
# The animation page's template, styles and scripts, embedded as string_views in a header of the
# build tree (generated/experiments/animation/animation_page_assets.h), re-made when one of them changes.
set(page_assets animation_page.html animation_page.css animation_frame_view.js animation_timelines.js animation_page.js)
list(TRANSFORM page_assets PREPEND animation/)
list(TRANSFORM page_assets PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/experiments/animation/animation_page_assets.h)
add_custom_command(OUTPUT ${page_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${page_header} -DNAMESPACE=rcdpr::experiments::internal
          "-DINPUTS=${page_assets}" -P ${PROJECT_SOURCE_DIR}/cmake/RcdprEmbedText.cmake
  DEPENDS ${page_assets} ${PROJECT_SOURCE_DIR}/cmake/RcdprEmbedText.cmake
  COMMENT "Embedding the animation page's template, styles and scripts"
  VERBATIM)
target_sources(rcdpr_experiments PRIVATE ${page_header})
# The header alone, for tools that read the sources without building them (.ci/check-lint).
add_custom_target(rcdpr_animation_page_assets DEPENDS ${page_header})
target_include_directories(rcdpr_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
