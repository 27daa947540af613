# CHOLMOD (SuiteSparse) ships no CMake package in Debian 12: find it and wrap it in the imported target
# homap::cholmod. Included by the build and by the installed homapConfig.cmake, because the static
# homap::operators links it. Sets HOMAP_CHOLMOD_FOUND.
if(TARGET homap::cholmod)
  set(HOMAP_CHOLMOD_FOUND TRUE)
  return()
endif()
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
  set(HOMAP_CHOLMOD_FOUND TRUE)
  add_library(homap::cholmod INTERFACE IMPORTED)
  set_target_properties(homap::cholmod PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_LIBRARY};${SUITESPARSECONFIG_LIBRARY}")
else()
  set(HOMAP_CHOLMOD_FOUND FALSE)
endif()
