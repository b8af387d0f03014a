# wmr_core: the robot, references, controllers, simulator, metrics and file formats.
# Plain C++20 + Eigen + nlohmann_json: no Qt, enforced by linking none.
add_library(wmr_core STATIC
  control/backstepping_law.cpp
  control/computed_torque.cpp
  control/controller.cpp
  control/fopid.cpp
  control/fractional.cpp
  control/gains.cpp
  control/kinematic.cpp
  control/paper_pid.cpp
  control/velocity_pid.cpp
  io/comparison_io.cpp
  io/json_reader.cpp
  io/report_io.cpp
  io/scenario.cpp
  io/scenario_io.cpp
  io/value_check.cpp
  metrics/tracking_metrics.cpp
  model/robot_dynamics.cpp
  optim/parallel_for.cpp
  optim/pso.cpp
  model/robot_params.cpp
  sim/simulation_settings.cpp
  sim/simulator.cpp
  trajectory/circle.cpp
  trajectory/lemniscate.cpp
  trajectory/line.cpp
  tuning/tuning_problem.cpp
  tuning/tuning_run.cpp
)
target_include_directories(wmr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wmr_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE wmr_warnings)
target_compile_features(wmr_core PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(wmr_core PUBLIC Threads::Threads)
