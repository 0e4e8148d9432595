# The browser build in headless Chromium (tests/web/e2e.mjs, one CTest test
# per case). The desktop build makes the fixtures: `thirdeye` writes the fake
# camera file (.y4m sink) and the desktop render, te_web_truth the synthetic
# scene's ground truth. web.install (npm ci of package-lock.json, skipped
# when done) runs first.
find_program(TE_NODE node)
find_program(TE_CHROMIUM chromium PATHS /usr/bin)
if(NOT TE_NODE OR NOT TE_CHROMIUM)
  message(FATAL_ERROR "the browser tests need node and chromium (Debian packages nodejs, chromium; "
                      "scripts/install-deps installs them); or configure with THIRDEYE_WEB_TESTS=OFF "
                      "and without out/web")
endif()
set(THIRDEYE_WEB_SITE "${PROJECT_SOURCE_DIR}/out/web" CACHE PATH "The site the browser tests open")

add_executable(te_web_truth SceneTruth.cpp)
target_link_libraries(te_web_truth PRIVATE te_demos nlohmann_json::nlohmann_json opencv_imgcodecs)
te_set_warnings(te_web_truth)

add_test(NAME web.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install)
set_tests_properties(web.install PROPERTIES FIXTURES_SETUP te_web_node_modules TIMEOUT 300 LABELS web)
# The fake camera file, the ground truth and the desktop render, once for all cases.
set(_fixtures ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
add_test(NAME web.fixtures
  COMMAND ${TE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.mjs --make-fixtures ${_fixtures}
          --site ${THIRDEYE_WEB_SITE} --thirdeye $<TARGET_FILE:thirdeye> --truth $<TARGET_FILE:te_web_truth>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(web.fixtures PROPERTIES FIXTURES_SETUP te_web_fixtures
  FIXTURES_REQUIRED te_web_node_modules TIMEOUT 300 LABELS web)
foreach(_case camera fallbacks denied badset calibration plain pages)
  add_test(NAME web.e2e.${_case}
    COMMAND ${TE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.mjs --case ${_case}
            --site ${THIRDEYE_WEB_SITE} --thirdeye $<TARGET_FILE:thirdeye>
            --truth $<TARGET_FILE:te_web_truth> --fixtures ${_fixtures}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # One Chromium at a time: each takes both cores of a small machine.
  set_tests_properties(web.e2e.${_case} PROPERTIES FIXTURES_REQUIRED "te_web_node_modules;te_web_fixtures"
    RESOURCE_LOCK te_chromium TIMEOUT 300 LABELS web)
endforeach()
