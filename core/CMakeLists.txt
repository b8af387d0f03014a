# The core: plain C++20 + Eigen + nlohmann_json, no Qt (enforced by linking none). One static
# library per layer of layers.txt, each linked only to the layers that table puts below it (so a
# program or test that links one layer gets no symbol of a layer above it); the include check
# tests/layering/check_layers.sh is what enforces the table for the code itself. wmr_core is all
# of them.
file(STRINGS layers.txt layer_lines REGEX "^[a-z]+:")
set(WMR_CORE_LAYERS "")
foreach(line IN LISTS layer_lines)
  string(REGEX MATCH "^[a-z]+" layer "${line}")
  string(REGEX REPLACE "^[a-z]+:[ ]*" "" deps "${line}")
  separate_arguments(deps)
  # A new source file in a layer's folder is part of it at the next build, with no edit here.
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp")
  add_library(wmr_${layer} STATIC ${sources})
  target_include_directories(wmr_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(wmr_${layer} PUBLIC cxx_std_20)
  target_link_libraries(wmr_${layer} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE wmr_warnings)
  foreach(dep IN LISTS deps)
    target_link_libraries(wmr_${layer} PUBLIC wmr_${dep})
  endforeach()
  list(APPEND WMR_CORE_LAYERS wmr_${layer})
endforeach()

# share/plants/realistic.json, the plant of docs/model.md §10 with plausible levels, compiled in so
# that the program and the window have it without a file beside them (one source: the JSON file).
file(READ "${PROJECT_SOURCE_DIR}/share/plants/realistic.json" WMR_REALISTIC_PLANT_JSON)
# And share/uncertainty/realistic.json, the uncertainty of docs/model.md §11 (the study of docs/uncertainty.md).
file(READ "${PROJECT_SOURCE_DIR}/share/uncertainty/realistic.json" WMR_REALISTIC_UNCERTAINTY_JSON)
configure_file(io/builtin_plants.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_plants.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/share/plants/realistic.json"
             "${PROJECT_SOURCE_DIR}/share/uncertainty/realistic.json")
target_sources(wmr_io PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_plants.cpp")

find_package(Threads REQUIRED)
# Sobol points and the normal quantile (header-only Boost: Debian's libboost-dev).
find_package(Boost 1.71 REQUIRED)
target_link_libraries(wmr_uncertainty PRIVATE Boost::headers)
target_link_libraries(wmr_optim PUBLIC Threads::Threads)
# The optimisers beside our PSO: pagmo2 (CMA-ES, DE, SaDE, its PSO) and NLopt's local
# methods for the polish (Debian's libpagmo-dev and libnlopt-cxx-dev). No -march=native anywhere: a
# translation unit that includes pagmo's headers must lay out its Eigen members as Debian's
# libpagmo does.
find_package(pagmo REQUIRED)
# NLopt's C++ build (libnlopt_cxx, whose nlopt.hpp throws exceptions) rather than its CMake
# packages: Debian ships two under the same package name, and find_package picks either.
find_library(WMR_NLOPT_CXX nlopt_cxx REQUIRED)
find_path(WMR_NLOPT_INCLUDE nlopt.hpp REQUIRED)
target_include_directories(wmr_optim SYSTEM PRIVATE ${WMR_NLOPT_INCLUDE})
target_link_libraries(wmr_optim PRIVATE Pagmo::pagmo ${WMR_NLOPT_CXX})
# pagmo's CMA-ES holds Eigen vectors that are copied in our translation unit and freed in
# libpagmo (or the other way round), so both must use the same allocator. Eigen switches to its
# own over-allocating one under AddressSanitizer (its malloc is 16-byte aligned all the same),
# which libpagmo's free() then rejects: keep plain malloc for the file that includes pagmo.
set_source_files_properties(optim/pagmo_optimiser.cpp PROPERTIES COMPILE_DEFINITIONS EIGEN_MALLOC_ALREADY_ALIGNED=1)

add_library(wmr_core INTERFACE)
target_link_libraries(wmr_core INTERFACE ${WMR_CORE_LAYERS})
