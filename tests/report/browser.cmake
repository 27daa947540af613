# Browser tests of the HTML report (headless Debian Chromium + playwright-core from report/viewer's lockfile).
# Screenshots: <build>/report-browser/*.png and <build>/report-browser-infer/*.png.
set(_browser_args --homap $<TARGET_FILE:homap_cli> --viewer-build ${CMAKE_BINARY_DIR}/report-viewer
                  --viewer-source ${CMAKE_SOURCE_DIR}/report/viewer)
add_test(NAME report_browser COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                     --out ${CMAKE_BINARY_DIR}/report-browser)
add_test(NAME report_browser_infer COMMAND ${HOMAP_NODE} ${CMAKE_CURRENT_LIST_DIR}/browser_test.mjs ${_browser_args}
                                           --out ${CMAKE_BINARY_DIR}/report-browser-infer --infer)
# One Chromium at a time (2 cores; SwiftShader renders on the CPU), and no concurrent npm ci fallback.
set_tests_properties(report_browser report_browser_infer PROPERTIES LABELS "report;browser" TIMEOUT 600
                     RESOURCE_LOCK homap_chromium)
