# Install rules and the CMake package: find_package(homap) + target_link_libraries(app homap::homap).
include(CMakePackageConfigHelpers)
set(HOMAP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/homap)

get_property(_homap_stages GLOBAL PROPERTY HOMAP_STAGE_TARGETS)
set_target_properties(homap PROPERTIES EXPORT_NAME homap)
install(TARGETS ${_homap_stages} homap EXPORT homapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS homap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/homap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT homapTargets NAMESPACE homap:: DESTINATION ${HOMAP_INSTALL_CMAKEDIR})

# The static libraries' private dependencies become link-only dependencies of the exported targets, so the
# config must find their packages too. Derived from the targets' link lists, so a dependency added or
# removed anywhere updates the config; a target without a known package stops the configure.
set(_homap_public_packages Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads homap::cholmod)
set(_homap_package_of_embree "embree 3")
set(_homap_package_of_fmt::fmt "fmt")
set(_homap_link_only_packages)
foreach(_stage ${_homap_stages})
  get_target_property(_libs ${_stage} LINK_LIBRARIES)
  if(NOT _libs)
    continue()
  endif()
  foreach(_lib ${_libs})
    if(_lib IN_LIST _homap_stages OR _lib IN_LIST _homap_public_packages)
      continue()
    endif()
    if(NOT DEFINED _homap_package_of_${_lib})
      message(FATAL_ERROR "${_stage} links ${_lib}: name its package in cmake/install.cmake so that the "
                          "installed homapConfig.cmake finds it")
    endif()
    list(APPEND _homap_link_only_packages "${_homap_package_of_${_lib}}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _homap_link_only_packages)
set(HOMAP_CONFIG_LINK_ONLY_DEPENDENCIES "")
foreach(_package ${_homap_link_only_packages})
  string(APPEND HOMAP_CONFIG_LINK_ONLY_DEPENDENCIES "find_dependency(${_package})\n")
endforeach()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/homapConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/homapConfig.cmake
                              INSTALL_DESTINATION ${HOMAP_INSTALL_CMAKEDIR})
# 0.x: minor versions may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/homapConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/homapConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/homapConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/homap_cholmod.cmake
        DESTINATION ${HOMAP_INSTALL_CMAKEDIR})
