# The physics library: pure C++ and Eigen, no OpenGL and no file formats.
add_library(brownout_physics
  obscuration.cpp
)
target_include_directories(brownout_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brownout_physics PUBLIC Eigen3::Eigen)
