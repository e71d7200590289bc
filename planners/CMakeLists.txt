# Planners: pure C++ over plain data. Must never link Box2D or do I/O.
add_library(depbench_planners
  geometry.cpp
  params.cpp
  pd_controller.cpp
  direct_planner.cpp
  registry.cpp
)
target_include_directories(depbench_planners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(depbench_planners PUBLIC Eigen3::Eigen)
