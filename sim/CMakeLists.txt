# Simulator: Box2D world, robot, sensors, scenario files, the closed-loop runner.
add_library(depbench_sim
  rng.cpp
  scenario.cpp
)
target_include_directories(depbench_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(depbench_sim PUBLIC depbench_planners box2d::box2d yaml-cpp)
