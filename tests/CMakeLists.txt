find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(wmr_core_tests
  core/common/value_check_test.cpp
  core/common/vector_state_test.cpp
  core/control/backstepping_law_test.cpp
  core/control/controller_test.cpp
  core/control/fopid_test.cpp
  core/control/gains_test.cpp
  core/io/gain_sets_test.cpp
  core/io/output_folder_test.cpp
  core/io/report_io_test.cpp
  core/io/scenario_io_test.cpp
  core/io/session_io_test.cpp
  core/io/user_path_io_test.cpp
  core/model/plant_test.cpp
  core/model/robot_dynamics_test.cpp
  core/optim/pagmo_optimiser_test.cpp
  core/optim/pso_test.cpp
  core/scenario/case_run_test.cpp
  core/scenario/parameter_paths_test.cpp
  core/scenario/recorded_case_test.cpp
  core/scenario/registry_test.cpp
  core/study/study_test.cpp
  core/uncertainty/uncertainty_test.cpp
  core/sim/default_step_test.cpp
  core/sim/integration_edges_test.cpp
  core/sim/integrators_test.cpp
  core/sim/plant_effects_test.cpp
  core/sim/plant_module_test.cpp
  core/sim/simulator_test.cpp
  core/sim/tracking_metrics_test.cpp
  core/trajectory/trajectory_test.cpp
  core/trajectory/user_path_test.cpp
  core/tuning/tuning_problem_test.cpp
  support/paper_cases.cpp
  support/test_effects.cpp
  support/vector_state_probe.cpp
)
target_include_directories(wmr_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wmr_core_tests PRIVATE wmr_core GTest::gtest_main wmr_warnings)
target_compile_definitions(wmr_core_tests PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}"
                           WMR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden/expected")
gtest_discover_tests(wmr_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# The core's layers (core/layers.txt): no include points up a layer; and the check itself can fail.
add_test(NAME core_layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.sh ${PROJECT_SOURCE_DIR}/core)
add_test(NAME core_layering_self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.sh --self-test)
set_tests_properties(core_layering core_layering_self_test PROPERTIES LABELS core)

# In a ThreadSanitizer tree (WMR_TSAN) only the tests that start threads are registered: the core,
# the UI and the window tests (offscreen), and the canary that shows the step can fail
# (tests/tsan/README.md). The command-line tests run wmr-tuner as a child process, whose only
# threads are the core's parallel PSO (covered by the core tests); the Xvfb window tests are left
# out because Qt's xcb platform has threads of its own (tests/tsan/README.md).
if(WMR_BUILD_APP AND NOT WMR_TSAN)
  add_executable(wmr_app_tests app/cli_test.cpp)
  target_link_libraries(wmr_app_tests PRIVATE wmr_core GTest::gtest_main wmr_warnings)
  target_compile_definitions(wmr_app_tests PRIVATE
    WMR_TUNER_BINARY="$<TARGET_FILE:wmr-tuner>"
    WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
  add_dependencies(wmr_app_tests wmr-tuner)
  gtest_discover_tests(wmr_app_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)
  # Behaviour kept to the byte across refactors: reports, CSVs, PSO histories and comparisons.
  add_test(NAME golden_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check.sh $<TARGET_FILE:wmr-tuner>)
  set_tests_properties(golden_outputs PROPERTIES LABELS app)
  # The README's tour, run as written.
  add_test(NAME readme_tour COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/tour_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(readme_tour PROPERTIES LABELS app)
endif()

if(WMR_BUILD_APP)
  add_executable(wmr_ui_tests
    ui/ui_test_main.cpp
    ui/arena/arena_widget_test.cpp
    ui/arena/offscreen_renderer_test.cpp
    ui/document/case_document_test.cpp
    ui/document/session_document_test.cpp
    ui/panels/slider_scale_test.cpp
    ui/panels/plant_panel_test.cpp
    ui/panels/scenario_panel_test.cpp
    ui/panels/pso_panel_test.cpp
    ui/panels/run_verdict_test.cpp
    ui/panels/gains_panel_test.cpp
    ui/panels/uncertainty_panel_test.cpp
    ui/plots/figure_widget_test.cpp
    ui/plots/run_series_test.cpp
    ui/workers/run_coordinator_test.cpp
    ui/workers/workers_test.cpp
    support/paper_cases.cpp
    support/test_effects.cpp)
  target_include_directories(wmr_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wmr_ui_tests PRIVATE wmr_ui GTest::gtest wmr_warnings)
  target_compile_definitions(wmr_ui_tests PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
  gtest_discover_tests(wmr_ui_tests PROPERTIES LABELS ui DISCOVERY_TIMEOUT 60
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  # ui/'s folders (ui/layers.txt): the document and the workers include no widget, and no folder
  # includes one the table does not allow.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
  find_path(WMR_QTCORE_DIR QObject PATHS ${Qt5Core_INCLUDE_DIRS} NO_DEFAULT_PATH REQUIRED)
  add_test(NAME ui_layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.sh --ui
           ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core ${WMR_QTCORE_DIR})
  set_tests_properties(ui_layering PROPERTIES LABELS ui)
  # The window (QtTest): each test function is a ctest test of its own.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  # A skipped window test fails (QtTest prints "SKIP  "); under TSan, so does any report in the
  # output, the recovery test's SIGKILLed child's included (it never reaches TSan's exit code).
  set(gui_fail_regex "SKIP  ")
  if(WMR_TSAN)
    list(APPEND gui_fail_regex "WARNING: ThreadSanitizer")
  endif()
  # A QtTest executable of window tests: each test function (a private slot "  void name() {" in
  # the source, but for cleanup, the kill test's child and the underXvfb* ones, which run under
  # Xvfb below) is a ctest test of its own, found in the source so that none is forgotten.
  function(wmr_window_tests target source class)
    add_executable(${target} ${source} support/paper_cases.cpp)
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE wmr_ui Qt5::Test wmr_warnings)
    target_compile_definitions(${target} PRIVATE WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}")
    file(STRINGS ${source} slots REGEX "^  void [A-Za-z0-9]+\\(\\) {")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
    foreach(line ${slots})
      string(REGEX REPLACE "^  void ([A-Za-z0-9]+)\\(\\) {.*" "\\1" fn "${line}")
      if(fn MATCHES "^(cleanup|init|initTestCase|cleanupTestCase|recoveryChild|underXvfb.*)$")
        continue()
      endif()
      # Under TSan, the tests that open a QFileDialog are left out: its QFileInfoGatherer thread
      # hands data over through Qt's futex-based mutex, which TSan cannot see (tests/tsan/README.md).
      if(WMR_TSAN AND fn MATCHES "^(theFileDialogsOpenInTheFolderLastUsed|theWindowsShortcutsWorkWhileABoxHasTheFocusAndSpaceTicksAFocusedBox|saveNeverReplacesASessionOfAnotherCaseWithoutAsking|exportingFiguresWritesThisCasesOnlyAndTheDialogKeepsItsChoices)$")
        continue()
      endif()
      add_test(NAME ${class}.${fn} COMMAND ${target} ${fn})
      set_tests_properties(${class}.${fn} PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                           FAIL_REGULAR_EXPRESSION "${gui_fail_regex}" TIMEOUT 120)
    endforeach()
  endfunction()
  wmr_window_tests(wmr_gui_tests gui/main_window_test.cpp MainWindowTest)
  # The window as a workbench (issue 15).
  wmr_window_tests(wmr_workbench_tests gui/workbench_test.cpp WorkbenchTest)
  # What a new user hit in the window (issue 27).
  wmr_window_tests(wmr_new_user_tests gui/new_user_test.cpp NewUserTest)
  # A user's path drawn on the trajectory plot (issue 16).
  wmr_window_tests(wmr_path_editing_tests gui/path_editing_test.cpp PathEditingTest)

  # The window paths under a real X server.
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN AND NOT WMR_TSAN)
    add_test(NAME gui_window_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:wmr_gui_tests>
                     underXvfbTheWindowShowsPlotsWithDataAndTheRobot)
    set_tests_properties(gui_window_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    # The same with the robot view forced onto the QOpenGLWidget (a hardware GL's path).
    add_test(NAME gui_window_gl_view_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:wmr_gui_tests>
                     underXvfbTheWindowShowsPlotsWithDataAndTheRobot)
    set_tests_properties(gui_window_gl_view_under_xvfb PROPERTIES LABELS gui
                         ENVIRONMENT "QT_QPA_PLATFORM=xcb;WMR_ROBOT_VIEW=gl" FAIL_REGULAR_EXPRESSION "SKIP  ")
    # No lost work, under a real X server: edit, pin, SIGKILL, restart, restore.
    add_test(NAME gui_recovery_after_a_kill_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:wmr_gui_tests>
                     anUnsavedSessionSurvivesAKillAndIsRestored)
    set_tests_properties(gui_recovery_after_a_kill_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    # Waypoints added, dragged and deleted with the mouse under a real X server (issue 16).
    add_test(NAME gui_path_editing_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:wmr_path_editing_tests>)
    set_tests_properties(gui_path_editing_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    # The keys under a real X server: its key bindings make Ctrl+E a line edit's "end of line".
    add_test(NAME gui_shortcuts_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:wmr_workbench_tests>
                     theWindowsShortcutsWorkWhileABoxHasTheFocusAndSpaceTicksAFocusedBox)
    set_tests_properties(gui_shortcuts_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    # Every optimiser's options inside the PSO dock, with a real X server's fonts (issue 27).
    add_test(NAME gui_pso_dock_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:wmr_new_user_tests>
                     everyOptimisersOptionsFitThePsoDock)
    set_tests_properties(gui_pso_dock_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    # A restart on a laptop's screen (issue 27).
    add_test(NAME gui_restart_on_a_small_screen_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1366x768x24" $<TARGET_FILE:wmr_new_user_tests>
                     aRestartOpensTheWindowInsideTheScreenWhereItWas)
    set_tests_properties(gui_restart_on_a_small_screen_under_xvfb PROPERTIES LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIP  ")
    add_test(NAME ui_window_under_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:wmr_ui_tests> --gtest_filter=ArenaWidget*)
    set_tests_properties(ui_window_under_xvfb PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         FAIL_REGULAR_EXPRESSION "SKIPPED \\]")
  endif()
endif()

if(WMR_TSAN)
  if(NOT WMR_BUILD_APP)
    message(FATAL_ERROR "WMR_TSAN needs WMR_BUILD_APP (its tests are mostly the UI's threads)")
  endif()
  add_executable(tsan_canary tsan/tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE wmr_ui)
  foreach(mode plain-race queued-lambda)
    add_test(NAME tsan_canary_reports_${mode} COMMAND tsan_canary ${mode})
    set_tests_properties(tsan_canary_reports_${mode} PROPERTIES LABELS tsan ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                         PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race")
  endforeach()
  add_test(NAME tsan_canary_thread_wake_is_clean COMMAND tsan_canary thread-wake)
  set_tests_properties(tsan_canary_thread_wake_is_clean PROPERTIES LABELS tsan ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       PASS_REGULAR_EXPRESSION "sum 499500" FAIL_REGULAR_EXPRESSION "ThreadSanitizer")
  add_custom_target(wmr_tsan_tests DEPENDS wmr_core_tests wmr_ui_tests wmr_gui_tests wmr_workbench_tests wmr_new_user_tests wmr_path_editing_tests tsan_canary)
endif()

# Every fuzz target's regression inputs and seed corpus, replayed without clang (tests/fuzz/).
if(NOT WMR_FUZZ AND NOT WMR_TSAN AND NOT WMR_SANITIZE AND WMR_BUILD_APP)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz-replay)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT WMR_SANITIZE AND NOT WMR_TSAN)
  add_subdirectory(benchmarks)
endif()
