# The physics library: pure C++, Eigen and SLEEF, no OpenGL and no file formats.
add_library(brownout_physics
  biot_savart.cpp
  obscuration.cpp
  free_wake.cpp
  ground_cover.cpp
  ground_cover_map.cpp
  cluster_transport.cpp
  deterministic_math.cpp
  dust_model.cpp
  mass_budget.cpp
  worker_pool.cpp
  physics_model.cpp
  physics_step.cpp
  snapshot.cpp
  entrainment.cpp
  simulation.cpp
  manoeuvre.cpp
  terrain_raycast.cpp
  trajectory.cpp
  visibility.cpp
  vortex_tree.cpp
  rotor.cpp
  wake_probes.cpp
  wall_jet.cpp
  wind.cpp
)
# OpenMP's simd pragmas only (no runtime) so the Biot-Savart kernel's
# reductions vectorise without -ffast-math; no errno from sqrt, which would
# keep it scalar; no fused multiply-adds, which would round a segment's
# ground-normal term and its image's differently (they must cancel exactly).
set_source_files_properties(biot_savart.cpp vortex_tree.cpp PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-ffp-contract=off")
if(BROWNOUT_SANITIZE)
  # UBSan's arithmetic checks keep the kernel's loops scalar (about 30x
  # slower under the sanitizer suite); it is plain float arithmetic on
  # arrays, which AddressSanitizer still checks.
  set_source_files_properties(biot_savart.cpp vortex_tree.cpp PROPERTIES
    COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-ffp-contract=off;-fno-sanitize=undefined")
endif()
target_include_directories(brownout_physics PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/brownout>)
# SLEEF's pure-C elementary functions: the same bits on every CPU
# (deterministic_math.h).
target_link_libraries(brownout_physics PUBLIC Eigen3::Eigen PRIVATE PkgConfig::SLEEF)
