# AR light effects (docs/effects.md). GL-free parts (options, light
# estimation, environment mapping, spherical harmonics, Poisson disks) live
# here; the parts that draw live in src/render/effects/ (the house rule: GL
# only in src/render and src/platform) and are built into the same module.
set(_te_fx_gl ${PROJECT_SOURCE_DIR}/src/render/effects)
te_add_module(effects
  SOURCES
    EffectsOptions.cpp PoissonDisk.cpp EnvironmentFaces.cpp SphericalHarmonics.cpp
    LightEstimator.cpp
    ${_te_fx_gl}/ShadowMap.cpp ${_te_fx_gl}/ShadowCatcher.cpp ${_te_fx_gl}/LitPass.cpp
    ${_te_fx_gl}/ScreenCopy.cpp ${_te_fx_gl}/EnvironmentCube.cpp
    ${_te_fx_gl}/RefractionRenderer.cpp
  PUBLIC_LIBS thirdeye::render thirdeye::config thirdeye::input thirdeye::core opencv_core glm::glm
  PRIVATE_LIBS PkgConfig::epoxy opencv_imgproc)
