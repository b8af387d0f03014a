# FindQwt: the imported target Qwt::Qwt for Debian's libqwt-qt5-dev (Qwt 6.1, Qt 5), which ships
# no CMake config (its pkg-config file drags in Qt5OpenGL and trips Qt's -reduce-relocations
# check, so it is not used).
#
# Qwt 6.1.4's headers are not valid C++20: qwt_series_store.h declares its destructor as
# `~QwtSeriesStore<T>()`, a template-id GCC 12 rejects in C++20 (fixed upstream in Qwt 6.2). Our
# UI code includes C++20 core headers, so rather than building it as C++17 we copy the Qwt headers
# into the build tree at configure time with that one declaration corrected, and put the copy
# first on the include path.

find_path(Qwt_SYSTEM_INCLUDE_DIR NAMES qwt.h PATHS /usr/include/qwt /usr/include/qt5/qwt /usr/local/include/qwt)
find_library(Qwt_LIBRARY NAMES qwt-qt5 qwt6-qt5 qwt)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt REQUIRED_VARS Qwt_LIBRARY Qwt_SYSTEM_INCLUDE_DIR)

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  set(Qwt_INCLUDE_DIR "${CMAKE_BINARY_DIR}/qwt-include")
  file(GLOB _qwt_headers "${Qwt_SYSTEM_INCLUDE_DIR}/*.h")
  file(MAKE_DIRECTORY "${Qwt_INCLUDE_DIR}")
  foreach(_header IN LISTS _qwt_headers)
    get_filename_component(_name "${_header}" NAME)
    file(READ "${_header}" _text)
    string(REPLACE "~QwtSeriesStore<T>();" "~QwtSeriesStore();" _text "${_text}")
    file(WRITE "${Qwt_INCLUDE_DIR}/${_name}.tmp" "${_text}")
    file(COPY_FILE "${Qwt_INCLUDE_DIR}/${_name}.tmp" "${Qwt_INCLUDE_DIR}/${_name}" ONLY_IF_DIFFERENT)
    file(REMOVE "${Qwt_INCLUDE_DIR}/${_name}.tmp")
  endforeach()
  add_library(Qwt::Qwt UNKNOWN IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "QWT_DLL")
endif()
mark_as_advanced(Qwt_SYSTEM_INCLUDE_DIR Qwt_LIBRARY)
