# The fuzz targets, built one of two ways (tests/fuzz/README.md says how each runs):
# - WMR_FUZZ (clang only: CXX=clang++-14 -DWMR_FUZZ=ON -DWMR_BUILD_APP=OFF): libFuzzer targets
#   fuzz_NAME, with ASan + UBSan, run by run.sh (share/test.sh --all);
# - otherwise (included by tests/ in a test build): fuzz_NAME_replay, the same target with
#   replay_main.cpp, and a ctest entry fuzz_replay_NAME over its regression inputs and seed corpus.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
set(WMR_FUZZ_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz)

function(wmr_fuzz_target name source)
  if(WMR_FUZZ)
    add_executable(${name} ${source})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    string(REGEX REPLACE "^fuzz_" "" target_id ${name})
    set(inputs)
    foreach(folder regressions/${target_id} corpus/${target_id})
      if(IS_DIRECTORY ${WMR_FUZZ_DIR}/${folder})
        list(APPEND inputs ${WMR_FUZZ_DIR}/${folder})
      endif()
    endforeach()
    set(name ${name}_replay)
    add_executable(${name} ${source} ${WMR_FUZZ_DIR}/replay_main.cpp)
    add_test(NAME fuzz_replay_${target_id} COMMAND ${name} ${inputs})
    set_tests_properties(fuzz_replay_${target_id} PROPERTIES LABELS fuzz TIMEOUT 300
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "none failed")
  endif()
  target_link_libraries(${name} PRIVATE wmr_core)
  target_compile_definitions(${name} PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}" ${ARGN})
  list(APPEND WMR_FUZZ_TARGETS ${name})
  set(WMR_FUZZ_TARGETS ${WMR_FUZZ_TARGETS} PARENT_SCOPE)
  set(WMR_FUZZ_LAST ${name} PARENT_SCOPE)
endfunction()

wmr_fuzz_target(fuzz_scenario fuzz_scenario.cpp)
wmr_fuzz_target(fuzz_session fuzz_session.cpp)
wmr_fuzz_target(fuzz_recorded_csv fuzz_recorded_csv.cpp)

# The command line and each list option: the real parser, from app/ (compiled once for the 7).
add_library(wmr_fuzz_cli STATIC ${PROJECT_SOURCE_DIR}/app/command_line.cpp ${PROJECT_SOURCE_DIR}/app/headless_report.cpp)
target_include_directories(wmr_fuzz_cli PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(wmr_fuzz_cli PUBLIC wmr_core Qt5::Core)
set(cli_sources fuzz_command_line.cpp)
foreach(option "" gains bounds tune-gains format size compare)
  if(option STREQUAL "")
    set(name fuzz_command_line)
    wmr_fuzz_target(${name} "${cli_sources}")
  else()
    string(REPLACE "-" "_" id ${option})
    set(name fuzz_option_${id})
    wmr_fuzz_target(${name} "${cli_sources}" WMR_FUZZ_OPTION="${option}")
  endif()
  target_link_libraries(${WMR_FUZZ_LAST} PRIVATE wmr_fuzz_cli)
endforeach()

if(WMR_FUZZ)
  add_custom_target(wmr_fuzz_targets DEPENDS ${WMR_FUZZ_TARGETS})
endif()
