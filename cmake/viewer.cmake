# The viewer page (issue 4; docs/viewer.md): viewer/build.mjs bundles viewer/src/*.js
# with three.js and OrbitControls (esbuild, from viewer/node_modules) into one page
# shell, written as a C++ constant into the build tree. The top-level CMakeLists
# compiles ${REGRIP_VIEWER_PAGE_CPP} into regrip_app, so `regrip view` needs no files
# at run time. Kept apart because it is a Node build step, not a layer; the browser
# tests are declared in test/CMakeLists.txt with the others.
#
# viewer/node_modules comes from `npm ci` (pinned by viewer/package-lock.json):
# scripts/install-deps runs it; the rule below runs it too when it is missing or
# older than the lock file, so a clean clone builds without a manual step.
find_program(REGRIP_NODE node REQUIRED)
find_program(REGRIP_NPM npm REQUIRED)

set(REGRIP_VIEWER_SRC ${CMAKE_SOURCE_DIR}/viewer)
set(REGRIP_VIEWER_OUT ${CMAKE_BINARY_DIR}/viewer)
set(REGRIP_VIEWER_PAGE_CPP ${REGRIP_VIEWER_OUT}/viewer_page_template.cpp)
set(viewer_modules_stamp ${REGRIP_VIEWER_SRC}/node_modules/.package-lock.json)

add_custom_command(
  OUTPUT ${viewer_modules_stamp}
  COMMAND ${REGRIP_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${REGRIP_VIEWER_SRC}
  DEPENDS ${REGRIP_VIEWER_SRC}/package.json ${REGRIP_VIEWER_SRC}/package-lock.json
  COMMENT "viewer: npm ci (three.js, esbuild, playwright-core)"
  VERBATIM)

file(GLOB viewer_js CONFIGURE_DEPENDS ${REGRIP_VIEWER_SRC}/src/*.js)
add_custom_command(
  OUTPUT ${REGRIP_VIEWER_PAGE_CPP} ${REGRIP_VIEWER_OUT}/viewer_page.html
  COMMAND ${REGRIP_NODE} ${REGRIP_VIEWER_SRC}/build.mjs --out-dir ${REGRIP_VIEWER_OUT}
  DEPENDS ${REGRIP_VIEWER_SRC}/build.mjs ${REGRIP_VIEWER_SRC}/template.html ${viewer_js} ${viewer_modules_stamp}
  COMMENT "viewer: bundling the page shell (esbuild)"
  VERBATIM)
