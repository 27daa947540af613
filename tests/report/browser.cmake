# Node.js tests of the report: the committed viewer bundle matches its sources (npm ci + esbuild), and browser
# tests (headless Debian Chromium + playwright-core from report/viewer's lockfile). Screenshots:
# <build>/report-browser/*.png, <build>/report-browser-infer/*.png, <build>/report-browser-field/*.png and
# <build>/report-browser-homeomorphism/*.png.
if(NOT HOMAP_NODE OR NOT HOMAP_NPM)
  message(STATUS "Node.js/npm not found: report viewer bundle and browser tests skipped (scripts/test.sh)")
  return()
endif()
add_test(NAME report_viewer_bundle
         COMMAND ${CMAKE_COMMAND} -DNODE=${HOMAP_NODE} -DNPM=${HOMAP_NPM} -DSOURCE=${CMAKE_SOURCE_DIR}/report/viewer
                 -DBUILD=${CMAKE_BINARY_DIR}/report-viewer -P ${CMAKE_SOURCE_DIR}/report/viewer/bundle.cmake)
# npm ci shares report-viewer with the browser tests: never two at once.
set_tests_properties(report_viewer_bundle PROPERTIES LABELS report TIMEOUT 600 RESOURCE_LOCK homap_chromium)
find_program(HOMAP_CHROMIUM chromium PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HOMAP_CHROMIUM)
  message(STATUS "/usr/bin/chromium not found: browser tests of the report skipped (scripts/test.sh installs it)")
  return()
endif()
set(_browser_args --homap $<TARGET_FILE:homap_cli> --viewer-build ${CMAKE_BINARY_DIR}/report-viewer
                  --viewer-source ${CMAKE_SOURCE_DIR}/report/viewer)
add_test(NAME report_browser COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                     --out ${CMAKE_BINARY_DIR}/report-browser)
add_test(NAME report_browser_infer COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                           --out ${CMAKE_BINARY_DIR}/report-browser-infer --infer)
add_test(NAME report_browser_field COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                           --out ${CMAKE_BINARY_DIR}/report-browser-field --field)
add_test(NAME report_browser_homeomorphism COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                                   --out ${CMAKE_BINARY_DIR}/report-browser-homeomorphism --homeomorphism)
# One Chromium at a time (2 cores; SwiftShader renders on the CPU), and no concurrent npm ci fallback.
set_tests_properties(report_browser report_browser_infer report_browser_field report_browser_homeomorphism PROPERTIES LABELS "report;browser" TIMEOUT 600
                     RESOURCE_LOCK homap_chromium)
