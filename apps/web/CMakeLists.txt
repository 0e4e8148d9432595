# thirdeye-web: the demos (te_demos, the same sources as the desktop's
# `thirdeye run`) and the browser bench in one WebAssembly program, loaded by
# the pages in apps/web/site (scripts/web-build assembles out/web/).
if(NOT EMSCRIPTEN)
  return()
endif()

add_executable(thirdeye-web main.cpp WebBench.cpp
  ${PROJECT_SOURCE_DIR}/apps/thirdeye/bench/BenchApp.cpp)
target_include_directories(thirdeye-web PRIVATE ${PROJECT_SOURCE_DIR}/apps/thirdeye) # <bench/...>
target_link_libraries(thirdeye-web PRIVATE te_demos thirdeye::app thirdeye::platform
  thirdeye::effects thirdeye::render thirdeye::input thirdeye::core)
te_set_warnings(thirdeye-web)
set_target_properties(thirdeye-web PROPERTIES SUFFIX ".js")

# The configurations travel in thirdeye-web.data (mounted at /configs).
set(_te_web_link
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sMAXIMUM_MEMORY=2147483648
  -sENVIRONMENT=web,worker
  -sINVOKE_RUN=0 -sEXIT_RUNTIME=0
  "-sEXPORTED_FUNCTIONS=_main,_te_web_markers_json,_te_web_stats_json"
  "-sEXPORTED_RUNTIME_METHODS=callMain,UTF8ToString,FS"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/configs@/configs")
if(THIRDEYE_WEB_VARIANT STREQUAL "simd-mt")
  # The pipeline's worker and the input's conversion threads start from the
  # pool: a thread made on demand would only start after the page's thread
  # yields, and joining it first would hang the page.
  list(APPEND _te_web_link -sPTHREAD_POOL_SIZE=6)
endif()
target_link_options(thirdeye-web PRIVATE ${_te_web_link})
set_property(TARGET thirdeye-web APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/configs)
