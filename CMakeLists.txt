cmake_minimum_required(VERSION 3.25)
project(wmr-tuner VERSION 0.1.0
        DESCRIPTION "Backstepping + PID trajectory tracking for a differential-drive robot, tuned by PSO"
        LANGUAGES CXX)

option(WMR_BUILD_TESTS "Build the GoogleTest suite and the benchmarks" OFF)
option(WMR_BUILD_APP "Build the wmr-tuner executable and the UI library (Qt 5, Qwt, OSMesa)" ON)
option(WMR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WMR_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan)" OFF)
option(WMR_TSAN "Build with ThreadSanitizer (the tests that start threads: tests/tsan/README.md)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

include(GNUInstallDirs)

add_library(wmr_warnings INTERFACE)
target_compile_options(wmr_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports std::string concatenation inside libstdc++ as overlapping memcpy
  # (a false positive, GCC bug 105329); it is not about our code.
  target_compile_options(wmr_warnings INTERFACE -Wno-restrict)
endif()

if(WMR_FUZZ)
  # Everything the fuzz targets link is instrumented for coverage and sanitised alike.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(WMR_SANITIZE)
  # Applied to every target of this build tree, so that the core library and the tests that
  # call it are instrumented alike.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(WMR_TSAN)
  if(WMR_SANITIZE OR WMR_FUZZ)
    message(FATAL_ERROR "WMR_TSAN cannot be combined with WMR_SANITIZE or WMR_FUZZ (TSan excludes ASan)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

# Installed location of the shipped scenarios, and the source tree's copy for uninstalled builds.
set(WMR_INSTALL_SCENARIO_DIR "${CMAKE_INSTALL_DATADIR}/wmr-tuner/scenarios")
set(WMR_SOURCE_SCENARIO_DIR "${PROJECT_SOURCE_DIR}/share/scenarios")

add_subdirectory(core)
if(WMR_BUILD_APP)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()

if(WMR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WMR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

install(DIRECTORY share/scenarios/ DESTINATION "${WMR_INSTALL_SCENARIO_DIR}" FILES_MATCHING PATTERN "*.json" PATTERN "*.csv")
