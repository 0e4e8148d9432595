# The AR scene the effects demos are made of (te::EffectsScene): the virtual
# object on the markers, its world anchor, the effect that draws it, the
# light estimate and the tuning panel, working on a te::App. Above app,
# effects and ui: none of them depends on it.
te_add_module(scene
  SOURCES SceneOptions.cpp SceneObject.cpp SceneAnchor.cpp EffectsScene.cpp
  PUBLIC_LIBS thirdeye::app thirdeye::effects thirdeye::ui thirdeye::render thirdeye::tracking
              thirdeye::markers thirdeye::config glm::glm
  PRIVATE_LIBS opencv_calib3d)
