# The live tuning panel: ParameterPanel, the GL-free model (which parameters,
# their values, checked edits, atomic save), beside gl/TuningPanel, which
# draws it with Dear ImGui.

# Dear ImGui's OpenGL 3 backend is compiled from the sources Debian's
# libimgui-dev ships (not copied into the repository), loading GL through
# libepoxy like the rest of the GL code.
if(EMSCRIPTEN)
  # scripts/web-deps ships the backend sources beside its libimgui.a; WebGL2
  # is OpenGL ES 3.0 (without the define the backend picks ES 2).
  add_library(te_imgui_backend OBJECT ${THIRDEYE_WEB_IMGUI_BACKEND})
  target_compile_definitions(te_imgui_backend PRIVATE IMGUI_IMPL_OPENGL_ES3)
  target_include_directories(te_imgui_backend PRIVATE ${THIRDEYE_WEB_IMGUI_BACKEND_DIR})
  target_link_libraries(te_imgui_backend PRIVATE PkgConfig::imgui)
  set(_te_imgui_backend_include ${THIRDEYE_WEB_IMGUI_BACKEND_DIR}/..) # <backends/...>
else()
  set(_te_imgui_backend /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
  if(NOT EXISTS ${_te_imgui_backend})
    message(FATAL_ERROR "${_te_imgui_backend} is missing: install libimgui-dev (scripts/install-deps)")
  endif()
  add_library(te_imgui_backend OBJECT ${_te_imgui_backend})
  target_compile_definitions(te_imgui_backend PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
  target_compile_options(te_imgui_backend PRIVATE -include epoxy/gl.h)
  target_include_directories(te_imgui_backend PRIVATE /usr/include/imgui/backends)
  target_link_libraries(te_imgui_backend PRIVATE PkgConfig::imgui PkgConfig::epoxy)
  set(_te_imgui_backend_include "")
endif()

te_add_module(ui
  SOURCES ParameterPanel.cpp gl/TuningPanel.cpp $<TARGET_OBJECTS:te_imgui_backend>
  PUBLIC_LIBS thirdeye::config thirdeye::core thirdeye::platform opencv_core
  PRIVATE_LIBS PkgConfig::imgui ${TE_EPOXY})
target_include_directories(te_ui PRIVATE ${PROJECT_SOURCE_DIR}/src ${_te_imgui_backend_include}) # <render/Gl.hpp>
