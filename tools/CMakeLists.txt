# Input layer (scene files, CSV tables) shared by the program, tests and fuzzers.
add_library(brownout_io
  aircraft_file.cpp
  briefing_overlay.cpp
  comparison_frame.cpp
  progress.cpp
  cli_args.cpp
  cluster_csv.cpp
  csv_table.cpp
  data_dirs.cpp
  flight_job.cpp
  ground_cover_file.cpp
  flight_metrics.cpp
  mpi_session.cpp
  output_folder.cpp
  physics_file.cpp
  plot_canvas.cpp
  png_write_queue.cpp
  render_job.cpp
  scene_file.cpp
  sweep_case.cpp
  sweep_file.cpp
  sweep_journal.cpp
  sweep_plot.cpp
  sweep_table.cpp
  trajectory_csv.cpp
  wind_table.cpp
  work_queue.cpp
  yaml_document.cpp
  yaml_reader.cpp
)
target_include_directories(brownout_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brownout_io PUBLIC brownout_render brownout_physics Threads::Threads PRIVATE PkgConfig::STB)
# Where tools/data_dirs.cpp finds shaders/ and assets/: PREFIX/share/brownout
# at the same place relative to the installed program (bin/) and library
# (lib/) under any prefix, else the source tree.
file(RELATIVE_PATH data_from_bindir "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/brownout")
file(RELATIVE_PATH data_from_libdir "/${CMAKE_INSTALL_LIBDIR}" "/${CMAKE_INSTALL_DATADIR}/brownout")
set_source_files_properties(data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "BROWNOUT_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}\";BROWNOUT_DATA_FROM_BINDIR=\"${data_from_bindir}\";BROWNOUT_DATA_FROM_LIBDIR=\"${data_from_libdir}\"")
target_link_libraries(brownout_io PRIVATE ${CMAKE_DL_LIBS})
# MPI is optional: without it sweeps and renders run in one process.
if(MPI_CXX_FOUND)
  target_link_libraries(brownout_io PUBLIC MPI::MPI_CXX)
  target_compile_definitions(brownout_io PUBLIC BROWNOUT_HAVE_MPI=1)
endif()

# The command-line program, at build/brownout.
add_executable(brownout
  main.cpp
  command_diff.cpp
  command_metrics.cpp
  command_probe.cpp
  command_render.cpp
  command_simulate.cpp
  command_snapshot.cpp
  command_sweep.cpp
  metrics_plot.cpp
)
target_link_libraries(brownout PRIVATE brownout_io PkgConfig::STB)
target_link_libraries(brownout PRIVATE brownout_version)  # --version (capi/)
set_target_properties(brownout PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Generator of the default landing-zone terrain (assets/terrain/).
add_executable(make_terrain make_terrain.cpp)
target_link_libraries(make_terrain PRIVATE Eigen3::Eigen)

# Generator of the stand-in cloud the demo and test scenes draw.
add_executable(make_demo_cloud make_demo_cloud.cpp)

# Example host program for the host-simulation API (physics/simulation.h).
add_executable(host_example host_example.cpp)
target_link_libraries(host_example PRIVATE brownout_io)

# The README's outwash figure from probe output (tools/outwash_figure.sh).
add_executable(make_outwash_figure make_outwash_figure.cpp)
target_link_libraries(make_outwash_figure PRIVATE brownout_io)
