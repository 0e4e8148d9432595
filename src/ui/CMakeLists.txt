# The live tuning panel: ParameterPanel, the GL-free model (which parameters,
# their values, checked edits, atomic save), beside gl/TuningPanel, which
# draws it with Dear ImGui.

# Dear ImGui's OpenGL 3 backend is compiled from the sources Debian's
# libimgui-dev ships (not copied into the repository), loading GL through
# libepoxy like the rest of the GL code.
set(_te_imgui_backend /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${_te_imgui_backend})
  message(FATAL_ERROR "${_te_imgui_backend} is missing: install libimgui-dev (scripts/install-deps)")
endif()
add_library(te_imgui_backend OBJECT ${_te_imgui_backend})
target_compile_definitions(te_imgui_backend PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(te_imgui_backend PRIVATE -include epoxy/gl.h)
target_include_directories(te_imgui_backend PRIVATE /usr/include/imgui/backends)
target_link_libraries(te_imgui_backend PRIVATE PkgConfig::imgui PkgConfig::epoxy)

te_add_module(ui
  SOURCES ParameterPanel.cpp gl/TuningPanel.cpp $<TARGET_OBJECTS:te_imgui_backend>
  PUBLIC_LIBS thirdeye::config thirdeye::core thirdeye::platform opencv_core
  PRIVATE_LIBS PkgConfig::imgui PkgConfig::epoxy)
target_include_directories(te_ui PRIVATE ${PROJECT_SOURCE_DIR}/src) # <render/Gl.hpp>
