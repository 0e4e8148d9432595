#include <render/Gl.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/effects/gl/EnvironmentCube.hpp>

namespace te {

void EnvironmentCube::update(const cv::Mat& bgr, const cv::Matx33d& K, int faceSize) {
    const double t0 = nowSeconds();
    m_faces.configure(K, bgr.size(), faceSize);
    m_faces.build(bgr);
    const double t1 = nowSeconds();
    if (m_texture.empty() || m_texture.size().width != faceSize) {
        TextureOptions to;
        to.filter = TextureFilter::Linear;
        to.wrap = TextureWrap::ClampToEdge;
        m_texture = Texture::cube(faceSize, TextureFormat::RGB8, to);
        m_texture.setSwizzle(Swizzle::SwapRB); // faces are BGR, as OpenCV makes them
#if !defined(__EMSCRIPTEN__)
        // Filter across face edges (always on in OpenGL ES 3 / WebGL2).
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
#endif
    }
    for (int f = 0; f < EnvironmentFaces::kFaces; ++f)
        m_texture.upload(m_faces.face(f), static_cast<CubeFace>(f));
    m_buildMs = (t1 - t0) * 1000.0;
    m_uploadMs = (nowSeconds() - t1) * 1000.0;
}

} // namespace te
