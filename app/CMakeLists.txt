find_package(Qt5 5.15 REQUIRED COMPONENTS Core Widgets)

add_executable(wmr-tuner
  ${PROJECT_SOURCE_DIR}/resources/wmr-tuner.qrc
  main.cpp
  headless_report.cpp
  headless_run.cpp
  command_line.cpp
  scenario_catalog.cpp
)
target_link_libraries(wmr-tuner PRIVATE wmr_core wmr_ui Qt5::Widgets wmr_warnings)
target_compile_definitions(wmr-tuner PRIVATE
  WMR_VERSION="${PROJECT_VERSION}"
  WMR_SOURCE_SCENARIO_DIR="${WMR_SOURCE_SCENARIO_DIR}"
  WMR_INSTALL_SCENARIO_REL="${WMR_INSTALL_SCENARIO_DIR}"
  QT_NO_EMIT)
# So that "build/app/wmr-tuner" is where the README and share/run.sh say it is.
set_target_properties(wmr-tuner PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/app" AUTORCC ON)
install(TARGETS wmr-tuner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/share/applications/wmr-tuner.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/wmr-tuner.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
