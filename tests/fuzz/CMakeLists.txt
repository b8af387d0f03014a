# libFuzzer targets (clang only: configure with CXX=clang++-14 -DWMR_FUZZ=ON -DWMR_BUILD_APP=OFF).
# Every target is built with ASan + UBSan; tests/fuzz/README.md says how they run.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)

function(wmr_fuzz_target name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE wmr_core)
  target_compile_definitions(${name} PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}" ${ARGN})
  list(APPEND WMR_FUZZ_TARGETS ${name})
  set(WMR_FUZZ_TARGETS ${WMR_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

wmr_fuzz_target(fuzz_scenario fuzz_scenario.cpp)
wmr_fuzz_target(fuzz_session fuzz_session.cpp)
wmr_fuzz_target(fuzz_recorded_csv fuzz_recorded_csv.cpp)

# The command line and each list option: the real parser, from app/.
set(cli_sources fuzz_command_line.cpp ${PROJECT_SOURCE_DIR}/app/command_line.cpp
                ${PROJECT_SOURCE_DIR}/app/headless_report.cpp)
foreach(option "" gains bounds tune-gains format size compare)
  if(option STREQUAL "")
    set(name fuzz_command_line)
    wmr_fuzz_target(${name} "${cli_sources}")
  else()
    string(REPLACE "-" "_" id ${option})
    set(name fuzz_option_${id})
    wmr_fuzz_target(${name} "${cli_sources}" WMR_FUZZ_OPTION="${option}")
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(${name} PRIVATE Qt5::Core)
endforeach()

add_custom_target(wmr_fuzz_targets DEPENDS ${WMR_FUZZ_TARGETS})
