include(GoogleTest)

# tests/<stage>/*.cpp -> executable test_<stage>; tests that need ../shared/data skip when it is absent.
get_filename_component(HOMAP_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
function(homap_test NAME)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${NAME}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test_${NAME} ${_src})
  target_include_directories(test_${NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(test_${NAME} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${NAME} PRIVATE
    HOMAP_SHARED_DATA="${HOMAP_SHARED_DATA}"
    HOMAP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HOMAP_CLI_PATH="$<TARGET_FILE:homap_cli>")
  gtest_discover_tests(test_${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${NAME})
endfunction()

homap_test(surface   homap_surface)
homap_test(io        homap_io homap_generate)
homap_test(generate  homap_generate homap_homology)
homap_test(operators homap_operators homap_io homap_generate)
homap_test(homology  homap_homology homap_io homap_generate)
homap_test(harmonic  homap_harmonic homap_io homap_generate)
homap_test(paths     homap_paths homap_io homap_generate)
homap_test(fields    homap_fields homap_io homap_generate)
homap_test(matching  homap_matching)
homap_test(maps      homap_maps homap_io homap_generate)
homap_test(degrade   homap_degrade homap_generate)
homap_test(infer     homap_infer homap_result_format homap_degrade homap_generate nlohmann_json::nlohmann_json)
homap_test(result_format homap_result_format homap_generate homap_io)
homap_test(report    homap_report homap_generate nlohmann_json::nlohmann_json)
include(report/browser.cmake)                  # headless-Chromium test of the HTML report
homap_test(cut_graph homap_cut_graph homap_io homap_generate)
homap_test(homeomorphism homap_homeomorphism homap_infer homap_result_format homap_io homap_generate)
homap_test(layout    homap_layout homap_infer homap_io homap_generate)
homap_test(cli       nlohmann_json::nlohmann_json homap_io)

# Adversarial corpus (tests/adversarial): hostile inputs to the CLI, one pytest file per class, one ctest each.
file(GLOB _adversarial CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/adversarial/test_*.py)
execute_process(COMMAND /usr/bin/python3 -c "import pytest" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(STATUS "pytest not found: adversarial CLI tests skipped (scripts/test.sh installs python3-pytest)")
  set(_adversarial)
endif()
foreach(_case ${_adversarial})
  get_filename_component(_name ${_case} NAME_WE)
  string(REPLACE "test_" "adversarial_" _name ${_name})
  add_test(NAME ${_name} COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/adversarial)
  set_tests_properties(${_name} PROPERTIES LABELS adversarial ENVIRONMENT "HOMAP_CLI=$<TARGET_FILE:homap_cli>")
endforeach()

# Installed-tree consumer (tests/install): cmake --install into a fresh prefix, then a project outside the tree
# finds it with find_package(homap), links homap::homap and runs.
option(HOMAP_TEST_INSTALL "Test the installed tree with a consumer project" ON)
if(HOMAP_TEST_INSTALL)
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DHOMAP_BUILD_DIR=${CMAKE_BINARY_DIR}
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
endif()
if(HOMAP_TEST_INSTALL AND HOMAP_BUILD_PYTHON)
  add_test(NAME pip_install COMMAND /usr/bin/python3 -m pytest -q -rs -p no:cacheprovider
                                    ${CMAKE_CURRENT_SOURCE_DIR}/install/test_pip_install.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(pip_install PROPERTIES LABELS install TIMEOUT 600 SKIP_REGULAR_EXPRESSION "[0-9]+ skipped"
                       ENVIRONMENT "HOMAP_CMAKE_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()
