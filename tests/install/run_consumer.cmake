# ctest install_consumer: installs the build tree into a fresh prefix, configures and builds
# tests/install/consumer against it (nothing else on the prefix path) and runs it.
# -D: HOMAP_BUILD_DIR, CONSUMER_SOURCE, WORK_DIR, GENERATOR, CXX_COMPILER, CXX_LAUNCHER (may be empty).
file(REMOVE_RECURSE ${WORK_DIR})
set(_prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "failed (${_rc}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${HOMAP_BUILD_DIR} --prefix ${_prefix})
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER}
    -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
run(${_prefix}/bin/homap --version)
