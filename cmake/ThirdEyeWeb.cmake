# The browser build (emcc, CMakePresets web-<variant>): the dependencies come
# from scripts/web-deps' prefix, THIRDEYE_WEB_DEPS, and every target gets the
# same flags from here (those the dependencies were compiled with).
#
# The variants (scripts/web-deps --list): simd-mt (-msimd128 -pthread: the
# tracker on a pthread through app.pipeline) and plain (neither).
set(THIRDEYE_WEB_DEPS "$ENV{THIRDEYE_WEB_DEPS}" CACHE PATH
    "Prefix printed by scripts/web-deps <variant> (holds thirdeye-web-deps.cmake)")
set(THIRDEYE_WEB_VARIANT "simd-mt" CACHE STRING "Browser build variant: simd-mt or plain")
set_property(CACHE THIRDEYE_WEB_VARIANT PROPERTY STRINGS simd-mt plain)
if(NOT THIRDEYE_WEB_DEPS OR NOT EXISTS "${THIRDEYE_WEB_DEPS}/thirdeye-web-deps.cmake")
  message(FATAL_ERROR "THIRDEYE_WEB_DEPS='${THIRDEYE_WEB_DEPS}' has no thirdeye-web-deps.cmake: "
                      "set it (environment or -D) to what `scripts/web-deps "
                      "${THIRDEYE_WEB_VARIANT}` prints")
endif()
include("${THIRDEYE_WEB_DEPS}/thirdeye-web-deps.cmake")
if(DEFINED THIRDEYE_WEB_DEPS_VARIANT AND NOT THIRDEYE_WEB_DEPS_VARIANT STREQUAL THIRDEYE_WEB_VARIANT)
  message(FATAL_ERROR "THIRDEYE_WEB_DEPS is built for '${THIRDEYE_WEB_DEPS_VARIANT}', this build is "
                      "'${THIRDEYE_WEB_VARIANT}': objects with and without -pthread cannot be linked")
endif()

# One place for the flags: compile (-fexceptions: emcc drops every throw's
# catch without it; the variant's -msimd128 -pthread) and link.
set(_te_web_flags -fexceptions)
if(THIRDEYE_WEB_VARIANT STREQUAL "simd-mt")
  list(APPEND _te_web_flags -msimd128 -pthread)
elseif(NOT THIRDEYE_WEB_VARIANT STREQUAL "plain")
  message(FATAL_ERROR "THIRDEYE_WEB_VARIANT: '${THIRDEYE_WEB_VARIANT}' is not simd-mt or plain")
endif()
add_compile_options(${_te_web_flags})
# Memory grows on demand: the frames' size is only known at run time. With
# -pthread this makes JavaScript's reads of the heap re-check its size
# (emcc warns about it); wasm code is not slowed, and the page's JavaScript
# touches the heap once per frame (the grey read-back), so growth stays on.
add_link_options(${_te_web_flags} -sALLOW_MEMORY_GROWTH=1 -sMAX_WEBGL_VERSION=2
                 -sINITIAL_MEMORY=67108864)
if(THIRDEYE_WEB_VARIANT STREQUAL "simd-mt")
  add_link_options(-Wno-pthreads-mem-growth)
endif()

# emcc's optimiser (-O1 and up) runs node scripts that need Debian's node
# modules: every link gets NODE_PATH, whoever runs the build.
if(NOT CMAKE_CXX_LINKER_LAUNCHER)
  set(CMAKE_CXX_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
endif()

find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

# The names the modules link natively, standing for the prefix's libraries.
function(_te_web_target name)
  if(NOT TARGET ${name})
    add_library(${name} INTERFACE IMPORTED)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()
_te_web_target(Threads::Threads) # -pthread is in every target's flags (simd-mt)
foreach(_t glm::glm nlohmann_json::nlohmann_json CLI11::CLI11 tinyobjloader::tinyobjloader
           TinyGLTF::TinyGLTF)
  _te_web_target(${_t} thirdeye_web::headers)
endforeach()
_te_web_target(PkgConfig::apriltag thirdeye_web::apriltag)
_te_web_target(PkgConfig::imgui thirdeye_web::imgui)
