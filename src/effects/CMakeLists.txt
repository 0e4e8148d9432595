# AR light effects (docs/effects.md): shadows, refraction, light estimation.
# The GL-free parts (options, light estimation, environment mapping,
# spherical harmonics, Poisson disks) sit in this folder; the parts that draw
# sit beside them in gl/ and reach GL only through render/Gl.hpp.
te_add_module(effects
  SOURCES
    EffectsOptions.cpp PoissonDisk.cpp EnvironmentFaces.cpp SphericalHarmonics.cpp
    LightEstimator.cpp
    gl/ShadowMap.cpp gl/ShadowCatcher.cpp gl/LitPass.cpp gl/ScreenCopy.cpp
    gl/EnvironmentCube.cpp gl/RefractionRenderer.cpp
  PUBLIC_LIBS thirdeye::render thirdeye::config thirdeye::input thirdeye::core opencv_core glm::glm
  PRIVATE_LIBS ${TE_EPOXY} opencv_imgproc)
target_include_directories(te_effects PRIVATE ${PROJECT_SOURCE_DIR}/src) # <render/Gl.hpp>
