# wmr_ui: the plot set and the robot view, shared by the GUI and the headless renderer.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Svg)
find_package(Qwt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

add_library(wmr_ui STATIC
  main_window.cpp
  main_window_files.cpp
  dialogs/export_dialog.cpp
  document/case_document.cpp
  document/recovery_file.cpp
  document/session_document.cpp
  document/edit_history.cpp
  input/shortcut_router.cpp
  input/wheel_guard.cpp
  panels/cases_panel.cpp
  panels/gain_sets_panel.cpp
  panels/gains_panel.cpp
  panels/pso_panel.cpp
  panels/number_box.cpp
  panels/robot_view.cpp
  panels/run_verdict.cpp
  panels/plant_panel.cpp
  panels/uncertainty_panel.cpp
  panels/scenario_panel.cpp
  workers/run_coordinator.cpp
  workers/simulation_worker.cpp
  workers/thread_wake.cpp
  workers/draw_throttle.cpp
  workers/tuning_worker.cpp
  arena/arena_display.cpp
  arena/arena_renderer.cpp
  arena/arena_scene.cpp
  arena/arena_widget.cpp
  arena/gl_functions.cpp
  arena/offscreen_renderer.cpp
  plots/comparison_widget.cpp
  plots/cursor_box.cpp
  plots/figure_set.cpp
  plots/figure_widget.cpp
  plots/image_document.cpp
  plots/path_editor.cpp
  plots/plot_exporter.cpp
  plots/plot_items.cpp
  plots/plot_style.cpp
  plots/run_series.cpp
  plots/study_plots.cpp
)
# The GUI's QObjects (panels, workers, window) declare signals: moc runs on them.
set_target_properties(wmr_ui PROPERTIES AUTOMOC ON)
target_include_directories(wmr_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No OpenGL::GL here: every GL call goes through the function table.
target_link_libraries(wmr_ui PUBLIC wmr_core Qt5::Widgets Qt5::Svg Qwt::Qwt PRIVATE PkgConfig::OSMesa wmr_warnings)
target_compile_definitions(wmr_ui PUBLIC QT_NO_EMIT)
