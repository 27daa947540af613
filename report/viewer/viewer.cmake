# The report's viewer: three.js and homap's viewer script, bundled by esbuild (build.mjs, from the committed
# lockfile) into the committed dist/viewer.js and compiled into homap_report as a string. The bundle is a
# reviewed, committed artifact so that building homap needs neither Node.js nor the npm registry; the test
# report_viewer_bundle (tests/report/browser.cmake) rebuilds it and fails when it is stale, and
# `cmake --build build --target viewer_bundle` rewrites it.
set(HOMAP_VIEWER_SOURCE ${CMAKE_CURRENT_LIST_DIR})
set(HOMAP_VIEWER_BUILD ${CMAKE_BINARY_DIR}/report-viewer)
add_custom_command(
  OUTPUT ${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${HOMAP_VIEWER_SOURCE}/dist/viewer.js -DOUT=${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp
          -P ${HOMAP_VIEWER_SOURCE}/embed.cmake
  DEPENDS ${HOMAP_VIEWER_SOURCE}/dist/viewer.js ${HOMAP_VIEWER_SOURCE}/embed.cmake
  COMMENT "report viewer: embedding report/viewer/dist/viewer.js"
  VERBATIM)
target_sources(homap_report PRIVATE ${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp)

find_program(HOMAP_NODE node)
find_program(HOMAP_NPM npm)
if(HOMAP_NODE AND HOMAP_NPM)
  add_custom_target(viewer_bundle
    COMMAND ${CMAKE_COMMAND} -DNODE=${HOMAP_NODE} -DNPM=${HOMAP_NPM} -DSOURCE=${HOMAP_VIEWER_SOURCE}
            -DBUILD=${HOMAP_VIEWER_BUILD} -DUPDATE=ON -P ${HOMAP_VIEWER_SOURCE}/bundle.cmake
    COMMENT "report viewer: rebuilding report/viewer/dist/viewer.js (npm ci + esbuild)"
    VERBATIM)
else()
  message(STATUS "Node.js/npm not found: the committed report viewer bundle is used as is; its rebuild "
                 "(target viewer_bundle) and the browser tests are off")
endif()
