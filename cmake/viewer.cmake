# The viewer (issue 4; docs/viewer.md). viewer/build.mjs bundles viewer/src/*.js with
# three.js and OrbitControls (esbuild, from viewer/node_modules) into one page
# shell, written as a C++ constant into the build tree and compiled into
# regrip_app, so `regrip view` needs no files at run time. The browser tests
# (test/viewer/) drive Debian's Chromium with playwright-core.
#
# viewer/node_modules comes from `npm ci` (pinned by viewer/package-lock.json):
# scripts/install-deps runs it; the rule below runs it too when it is missing or
# older than the lock file, so a clean clone builds without a manual step.
find_program(REGRIP_NODE node REQUIRED)
find_program(REGRIP_NPM npm REQUIRED)

set(REGRIP_VIEWER_SRC ${CMAKE_SOURCE_DIR}/viewer)
set(REGRIP_VIEWER_OUT ${CMAKE_BINARY_DIR}/viewer)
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
  OUTPUT ${REGRIP_VIEWER_OUT}/viewer_page_template.cpp ${REGRIP_VIEWER_OUT}/viewer_page.html
  COMMAND ${REGRIP_NODE} ${REGRIP_VIEWER_SRC}/build.mjs --out-dir ${REGRIP_VIEWER_OUT}
  DEPENDS ${REGRIP_VIEWER_SRC}/build.mjs ${REGRIP_VIEWER_SRC}/template.html ${viewer_js} ${viewer_modules_stamp}
  COMMENT "viewer: bundling the page shell (esbuild)"
  VERBATIM)

# src/app/*.cpp is globbed by the top-level CMakeLists; the viewer's own folder is not.
file(GLOB viewer_cpp CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/viewer/*.cpp)
target_sources(regrip_app PRIVATE ${viewer_cpp} ${REGRIP_VIEWER_OUT}/viewer_page_template.cpp)

# Tests (test/viewer/, Node's built-in runner): viewer.fixtures writes a small
# store, a path and the pages; viewer.browser drives them in headless Chromium;
# viewer.cli checks the command's errors, written files and --png; viewer.robot the
# robot's bodies and the grasp zones on the roadmap (docs/viewer.md).
if(REGRIP_BUILD_TESTS)
  set(viewer_test_env REGRIP_BINARY=$<TARGET_FILE:regrip> REGRIP_VIEWER_FIXTURES=${CMAKE_BINARY_DIR}/test/viewer)
  add_test(NAME viewer.fixtures
           COMMAND ${CMAKE_COMMAND} -E env ${viewer_test_env} ${REGRIP_NODE} ${CMAKE_SOURCE_DIR}/test/viewer/make_fixtures.mjs)
  set_tests_properties(viewer.fixtures PROPERTIES FIXTURES_SETUP viewer_pages TIMEOUT 300)
  foreach(t browser cli robot plan)
    add_test(NAME viewer.${t}
             COMMAND ${CMAKE_COMMAND} -E env ${viewer_test_env} ${REGRIP_NODE} --test
                     ${CMAKE_SOURCE_DIR}/test/viewer/${t}.test.mjs)
    set_tests_properties(viewer.${t} PROPERTIES FIXTURES_REQUIRED viewer_pages TIMEOUT 180)
  endforeach()
endif()
