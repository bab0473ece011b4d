# tests/web: end-to-end tests of the web views in headless Chromium (Debian's chromium package, driven by
# playwright-core from the front end's node_modules): the dashboard against a real dragfleetd started by the test,
# and the report.html pages of the CLI opened from disk without network. Label "e2e" (part of the default
# `ctest -LE scenario` run). Screenshots and timings go to ${CMAKE_CURRENT_BINARY_DIR}/artifacts.
if(NOT DRAGFLEET_BUILD_WEB)
  message(STATUS "tests/web: the web front end is not built (DRAGFLEET_BUILD_WEB=OFF): no e2e tests")
  return()
endif()
find_program(DRAGFLEET_CHROMIUM NAMES chromium chromium-browser)
if(NOT DRAGFLEET_CHROMIUM)
  set(DRAGFLEET_CHROMIUM /usr/bin/chromium)  # the tests fail with a message naming the package to install
endif()
set(e2e_env
  DRAGFLEETD=$<TARGET_FILE:dragfleetd>
  DRAGFLEET_CLI=$<TARGET_FILE:dragfleet>
  DRAGFLEET_CHROMIUM=${DRAGFLEET_CHROMIUM}
  DRAGFLEET_WEB_NODE_MODULES=${DRAGFLEET_WEB_NODE_MODULES}
  DRAGFLEET_WEB_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}
  DRAGFLEET_E2E_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts)
foreach(name dashboard reports)
  add_test(NAME e2e_web_${name}
           COMMAND ${DRAGFLEET_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/${name}.e2e.test.mjs)
  set_tests_properties(e2e_web_${name} PROPERTIES LABELS e2e ENVIRONMENT "${e2e_env}" TIMEOUT 300)
endforeach()
