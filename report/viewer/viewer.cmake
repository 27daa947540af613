# The report's viewer: three.js and homap's viewer script bundled by esbuild at build time and compiled into
# homap_report as a string. npm packages are installed from the committed lockfile into the build folder
# (never into the source tree, so several build folders can build at once).
find_program(HOMAP_NODE node)
find_program(HOMAP_NPM npm)
if(NOT HOMAP_NODE OR NOT HOMAP_NPM)
  message(FATAL_ERROR "homap's HTML report inlines a three.js viewer bundled at build time, which needs Node.js "
                      "and npm (Debian: apt-get install nodejs npm). Neither is needed to view a report.")
endif()
set(HOMAP_VIEWER_SOURCE ${CMAKE_CURRENT_LIST_DIR})
set(HOMAP_VIEWER_BUILD ${CMAKE_BINARY_DIR}/report-viewer)
set(HOMAP_VIEWER_NODE_MODULES ${HOMAP_VIEWER_BUILD}/node_modules CACHE INTERNAL "")
file(GLOB HOMAP_VIEWER_SOURCES CONFIGURE_DEPENDS ${HOMAP_VIEWER_SOURCE}/src/*)

# npm ci of the committed lockfile, re-run when it changes.
add_custom_command(
  OUTPUT ${HOMAP_VIEWER_BUILD}/npm-ci.stamp
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${HOMAP_VIEWER_SOURCE}/package.json
          ${HOMAP_VIEWER_SOURCE}/package-lock.json ${HOMAP_VIEWER_BUILD}/
  COMMAND ${HOMAP_NPM} ci --no-audit --no-fund --loglevel=error --prefix ${HOMAP_VIEWER_BUILD}
  COMMAND ${CMAKE_COMMAND} -E touch ${HOMAP_VIEWER_BUILD}/npm-ci.stamp
  DEPENDS ${HOMAP_VIEWER_SOURCE}/package.json ${HOMAP_VIEWER_SOURCE}/package-lock.json
  WORKING_DIRECTORY ${HOMAP_VIEWER_BUILD}
  COMMENT "report viewer: npm ci (three.js, esbuild, playwright-core) from report/viewer/package-lock.json"
  VERBATIM)
add_custom_command(
  OUTPUT ${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp ${HOMAP_VIEWER_BUILD}/viewer.js
  COMMAND ${HOMAP_NODE} ${HOMAP_VIEWER_SOURCE}/build.mjs ${HOMAP_VIEWER_NODE_MODULES}
          ${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp
          ${HOMAP_VIEWER_BUILD}/viewer.js
  DEPENDS ${HOMAP_VIEWER_BUILD}/npm-ci.stamp ${HOMAP_VIEWER_SOURCE}/build.mjs ${HOMAP_VIEWER_SOURCES}
  COMMENT "report viewer: bundling three.js + viewer into viewer_bundle.cpp"
  VERBATIM)
target_sources(homap_report PRIVATE ${HOMAP_VIEWER_BUILD}/viewer_bundle.cpp)
