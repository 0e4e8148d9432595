// The synthetic scene's camera: intrinsics from the options and the
// per-pixel rays through the inverse lens model (one Newton solve per pixel,
// hence -O3 in CMakeLists.txt).
#include "SceneCamera.hpp"

#include "Calibration.hpp"
#include "SceneMath.hpp"

#include <cmath>
#include <limits>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>

namespace te::detail {

SceneCamera::SceneCamera(const SyntheticOptions& o)
    : m_width(o.size.width), m_height(o.size.height) {
    if (o.intrinsics) {
        m_cam = scaleIntrinsics(*o.intrinsics, o.size);
    } else if (!o.calibrationFile.empty()) {
        CameraIntrinsics c =
            loadIntrinsics(o.calibrationFile, "input.synthetic.camera.calibrationfile");
        if (c.imageSize.width <= 0)
            logWarning("input.synthetic.camera.calibrationfile: '" + o.calibrationFile +
                       "' has no image_width/image_height; using its intrinsics unscaled for " +
                       std::to_string(m_width) + "x" + std::to_string(m_height));
        m_cam = scaleIntrinsics(c, o.size);
    } else {
        const double f = 0.5 * m_width / std::tan(rad(o.fov) / 2);
        m_cam.K = cv::Matx33d(f, 0, (m_width - 1) / 2.0, 0, f, (m_height - 1) / 2.0, 0, 0, 1);
        m_cam.imageSize = o.size;
    }
    if (!o.distortion.empty())
        m_cam.distortion = cv::Mat(o.distortion, true).reshape(1, 1);
    if (m_cam.distortion.empty())
        m_cam.distortion = cv::Mat::zeros(1, 5, CV_64F);
    if (m_cam.distortion.cols > 8)
        throw Error("input.synthetic.camera: distortion models with more than 8 coefficients "
                    "(thin prism, tilt) are not supported by the synthetic scene");
    m_dist = Distortion::from(m_cam.distortion);
    m_Kinv = m_cam.K.inv();
    buildRays();
}

void SceneCamera::buildRays() {
    const int W = m_width, H = m_height;
    m_rays.create(H + 2, W + 2, CV_32FC2);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    cv::parallel_for_(cv::Range(0, H + 2), [&](const cv::Range& r) {
        for (int gy = r.start; gy < r.end; ++gy) {
            cv::Vec2f* row = m_rays.ptr<cv::Vec2f>(gy);
            double x = 0, y = 0;
            bool warm = false;
            for (int gx = 0; gx < W + 2; ++gx) {
                const cv::Vec3d d = m_Kinv * cv::Vec3d(gx - 1, gy - 1, 1);
                if (!warm) {
                    x = d[0];
                    y = d[1];
                }
                warm = m_dist.invert(d[0], d[1], x, y);
                row[gx] = warm ? cv::Vec2f(float(x), float(y)) : cv::Vec2f(nan, nan);
            }
        }
    });
}

} // namespace te::detail
