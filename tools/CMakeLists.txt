# Input layer (scene files, CSV tables) shared by the program, tests and fuzzers.
add_library(brownout_io
  scene/aircraft_file.cpp
  job/briefing_overlay.cpp
  job/comparison_frame.cpp
  cli/progress.cpp
  cli/cli_args.cpp
  scene/cluster_csv.cpp
  scene/csv_table.cpp
  scene/data_dirs.cpp
  job/flight_job.cpp
  scene/ground_cover_file.cpp
  job/flight_metrics.cpp
  job/mpi_session.cpp
  job/output_folder.cpp
  job/physics_file.cpp
  job/plot_canvas.cpp
  job/png_write_queue.cpp
  job/render_job.cpp
  scene/aircraft_reader.cpp
  scene/drawn_terrain.cpp
  scene/dust_reader.cpp
  scene/ground_cover_reader.cpp
  scene/lighting_reader.cpp
  scene/scene_file.cpp
  scene/terrain_reader.cpp
  scene/trajectory_reader.cpp
  scene/views_reader.cpp
  sweep/sweep_case.cpp
  sweep/sweep_file.cpp
  sweep/sweep_journal.cpp
  sweep/sweep_plot.cpp
  sweep/sweep_table.cpp
  scene/trajectory_csv.cpp
  scene/wind_table.cpp
  job/work_queue.cpp
  scene/yaml_document.cpp
  scene/yaml_reader.cpp
)
target_include_directories(brownout_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brownout_io PUBLIC brownout_render brownout_physics Threads::Threads PRIVATE PkgConfig::STB)
# Where tools/scene/data_dirs.cpp finds shaders/ and assets/: PREFIX/share/brownout
# at the same place relative to the installed program (bin/) and library
# (lib/) under any prefix, else the source tree.
file(RELATIVE_PATH data_from_bindir "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/brownout")
file(RELATIVE_PATH data_from_libdir "/${CMAKE_INSTALL_LIBDIR}" "/${CMAKE_INSTALL_DATADIR}/brownout")
set_source_files_properties(scene/data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "BROWNOUT_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\";BROWNOUT_DATA_FROM_BINDIR=\"${data_from_bindir}\";BROWNOUT_DATA_FROM_LIBDIR=\"${data_from_libdir}\"")
target_link_libraries(brownout_io PRIVATE ${CMAKE_DL_LIBS})
# MPI is optional: without it sweeps and renders run in one process.
if(MPI_CXX_FOUND)
  target_link_libraries(brownout_io PUBLIC MPI::MPI_CXX)
  target_compile_definitions(brownout_io PUBLIC BROWNOUT_HAVE_MPI=1)
endif()

# The command-line program, at build/brownout.
add_executable(brownout
  cli/main.cpp
  cli/command_diff.cpp
  cli/command_metrics.cpp
  cli/command_probe.cpp
  cli/command_render.cpp
  cli/command_simulate.cpp
  cli/command_snapshot.cpp
  cli/command_sweep.cpp
  cli/metrics_plot.cpp
)
target_link_libraries(brownout PRIVATE brownout_io PkgConfig::STB)
target_link_libraries(brownout PRIVATE brownout_version)  # --version (capi/)
set_target_properties(brownout PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Generator of the default landing-zone terrain (assets/terrain/).
add_executable(make_terrain programs/make_terrain.cpp)
target_link_libraries(make_terrain PRIVATE Eigen3::Eigen)

# Generator of the stand-in cloud the demo and test scenes draw.
add_executable(make_demo_cloud programs/make_demo_cloud.cpp)
target_include_directories(make_demo_cloud PRIVATE ${PROJECT_SOURCE_DIR})

# Example host program for the host-simulation API (physics/simulation.h).
add_executable(host_example programs/host_example.cpp)
target_link_libraries(host_example PRIVATE brownout_io)

# The README's outwash figure from probe output (tools/outwash_figure.sh).
add_executable(make_outwash_figure programs/make_outwash_figure.cpp)
target_link_libraries(make_outwash_figure PRIVATE brownout_io)
