file(GLOB _py_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT _py_src)
  return()
endif()
# NO_EXTRAS: no LTO (it only slows the link and warns about serial LTRANS jobs).
pybind11_add_module(_homap NO_EXTRAS ${_py_src})
target_link_libraries(_homap PRIVATE homap)
# Put the extension next to the pure-Python package so `PYTHONPATH=<build>/python` works.
set(_py_out ${CMAKE_BINARY_DIR}/python/homap)
set_target_properties(_homap PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_py_out})
# Copy the pure-Python modules at build time (not configure time), so edits are picked up by every rebuild.
file(GLOB _py_pkg CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/homap/*.py)
set(_py_copies)
foreach(_f ${_py_pkg})
  get_filename_component(_name ${_f} NAME)
  add_custom_command(OUTPUT ${_py_out}/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${_py_out}/${_name}
                     DEPENDS ${_f} COMMENT "python/homap/${_name}")
  list(APPEND _py_copies ${_py_out}/${_name})
endforeach()
add_custom_target(homap_python ALL DEPENDS ${_py_copies})
add_dependencies(_homap homap_python)
