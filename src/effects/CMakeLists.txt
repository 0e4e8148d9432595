# AR light effects (docs/effects.md). GL-free parts (options, light
# estimation, environment mapping, spherical harmonics, Poisson disks) live
# here; the parts that draw live in src/render/effects/ (the house rule: GL
# only in src/render and src/platform) and are built into the same module.
set(_te_fx_gl ${PROJECT_SOURCE_DIR}/src/render/effects)
te_add_module(effects
  SOURCES
    EffectsOptions.cpp PoissonDisk.cpp EnvironmentFaces.cpp SphericalHarmonics.cpp
    LightEstimator.cpp ParameterPanel.cpp
    ${_te_fx_gl}/ShadowMap.cpp ${_te_fx_gl}/ShadowCatcher.cpp ${_te_fx_gl}/LitPass.cpp
    ${_te_fx_gl}/ScreenCopy.cpp ${_te_fx_gl}/EnvironmentCube.cpp
    ${_te_fx_gl}/RefractionRenderer.cpp
  PUBLIC_LIBS thirdeye::render thirdeye::config thirdeye::input thirdeye::core opencv_core glm::glm
  PRIVATE_LIBS PkgConfig::epoxy opencv_imgproc)

# The live tuning panel: Dear ImGui (Debian libimgui-dev) with its OpenGL 3
# backend, compiled from the sources the package ships (not copied into the
# repository), loading GL through libepoxy like the rest of render/.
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
  SOURCES ${_te_fx_gl}/TuningPanel.cpp $<TARGET_OBJECTS:te_imgui_backend>
  PUBLIC_LIBS thirdeye::effects thirdeye::platform
  PRIVATE_LIBS PkgConfig::imgui PkgConfig::epoxy)

# The framework's schema (src/app/Parameters.cpp) includes the effects'
# parameters, so the app layer links them.
target_link_libraries(te_app PUBLIC te_effects)
