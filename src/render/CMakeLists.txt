# Context-agnostic GL code: shaders, textures, meshes, framebuffers, the
# camera background. GL only through src/render/Gl.hpp (libepoxy).

# Every file in shaders/ is embedded as a raw string literal (EmbeddedShaders.hpp).
file(GLOB _te_shader_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/effects/*.vert ${PROJECT_SOURCE_DIR}/shaders/effects/*.frag ${PROJECT_SOURCE_DIR}/shaders/effects/*.glsl
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(_te_shader_cpp ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaderData.cpp)
add_custom_command(OUTPUT ${_te_shader_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_te_shader_cpp} "-DSHADERS=${_te_shader_files}"
          -P ${PROJECT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  DEPENDS ${_te_shader_files} ${PROJECT_SOURCE_DIR}/shaders/EmbedShaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

te_add_module(render
  SOURCES
    GlState.cpp Shader.cpp ShaderSource.cpp EmbeddedShaders.cpp ${_te_shader_cpp}
    Texture.cpp TextureStreamer.cpp Framebuffer.cpp Background.cpp
    MeshData.cpp Mesh.cpp ModelData.cpp ModelGltf.cpp Model.cpp
    RenderOptions.cpp
  PUBLIC_LIBS thirdeye::core thirdeye::config thirdeye::input opencv_core glm::glm
  PRIVATE_LIBS ${TE_EPOXY} opencv_imgproc opencv_imgcodecs
               tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
