add_executable(wmr_benchmarks sim_benchmark.cpp bare_loop.cpp ../support/vector_state_probe.cpp)
target_include_directories(wmr_benchmarks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wmr_benchmarks PRIVATE wmr_core benchmark::benchmark wmr_warnings)
target_compile_definitions(wmr_benchmarks PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
# A smoke run in the suite: the benchmark binary works and its bare loop matches the simulator.
add_test(NAME benchmarks_smoke COMMAND wmr_benchmarks --benchmark_min_time=0.01)
set_tests_properties(benchmarks_smoke PROPERTIES LABELS benchmark)

# The optimiser protocol (tests/benchmarks/README.md): methods × cases × seeds, a Markdown table.
add_executable(wmr_optimiser_protocol optimiser_protocol.cpp)
target_link_libraries(wmr_optimiser_protocol PRIVATE wmr_core wmr_warnings)
target_compile_definitions(wmr_optimiser_protocol PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
# A smoke run in the suite: two seeds of a small budget, every kind of method.
add_test(NAME optimiser_protocol_smoke
         COMMAND wmr_optimiser_protocol --cases circle-1 --seeds 2 --budget 100 pso cmaes de+bobyqa:0.3)
set_tests_properties(optimiser_protocol_smoke PROPERTIES LABELS benchmark)

if(WMR_BUILD_APP)
  # The window's responsiveness (slider → replot, GUI-thread gaps during the PSO, Stop → idle).
  add_executable(wmr_gui_benchmark gui_benchmark.cpp ../support/paper_cases.cpp)
  target_include_directories(wmr_gui_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(wmr_gui_benchmark PRIVATE wmr_ui wmr_warnings)
  target_compile_definitions(wmr_gui_benchmark PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
  add_test(NAME gui_benchmark_smoke COMMAND wmr_gui_benchmark --quick)
  set_tests_properties(gui_benchmark_smoke PROPERTIES LABELS benchmark ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
