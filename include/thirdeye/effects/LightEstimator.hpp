// LightEstimator: the real scene's light estimated from each camera frame,
// so virtual objects get brighter or darker, warmer or cooler with the
// picture (thesis §6.2.2), plus an ARCore-like environment estimate:
//  - ambient intensity: the mean luma of the frame — read straight from the
//    Y plane for YUV frames (NV21, NV12, I420, YUYV), BT.601 luma of RGB
//    otherwise — sampled every `stride` pixels and smoothed over time with
//    an exponential filter of time constant `smoothing` (frame media time);
//  - colour: grey-world mean colour, its correlated colour temperature
//    (McCamy's formula) and the illuminant tint that white-balances it;
//  - spherical harmonics: a thumbnail of the frame mapped onto the
//    environment sphere (EnvironmentFaces: the camera's view in front,
//    mirrored behind), projected on second-order SH; from them the ambient
//    irradiance per normal and the dominant light direction.
// docs/effects.md explains the method and its limits (one LDR frame sees
// only what is in front of the camera; the direction is a hint, not a
// measurement).
//
// Hot path: buffers are allocated when the frame size changes, then reused;
// update() allocates nothing. Values are in display (sRGB-encoded) units
// 0..1, like the rest of the renderer's lighting.
//
//   te::LightEstimator est(te::lightEstimationOptions(pl));
//   est.setCamera(camera.intrinsics().K, frame.size);
//   const te::LightEstimate& e = est.update(frame);
//   te::LightUniforms u = te::lightUniforms(options, e);   // for shaders/effects/lit.frag
#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <opencv2/core.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <thirdeye/effects/EnvironmentFaces.hpp>
#include <thirdeye/effects/SphericalHarmonics.hpp>
#include <thirdeye/input/Frame.hpp>
#include <vector>

namespace te {

/// The light of the scene as estimated from the frames so far.
struct LightEstimate {
    bool valid = false;        ///< a frame has been seen
    float frameLuma = 0;       ///< mean luma of the last frame, 0..1
    float intensity = 0;       ///< smoothed mean luma, 0..1
    float scale = 1;           ///< intensity / reference, clamped to minScale..maxScale
    glm::vec3 meanColor{0.0f}; ///< smoothed mean RGB, 0..1
    /// Smoothed illuminant colour with unit luma (multiply the virtual
    /// light by it to take on the scene's colour cast).
    glm::vec3 illuminant{1.0f};
    double colorTemperature = 6504; ///< correlated colour temperature of meanColor, K
    Sh9 sh{};                       ///< smoothed radiance SH, OpenGL camera frame
    /// Towards the dominant light, OpenGL camera frame (x right, y up, z to the viewer).
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    float directionality = 0; ///< 0 = uniform light .. 1 = a single light (confidence)
    double time = 0;          ///< media time of the last frame, s
};

/// What shaders/effects/lit.frag needs from an estimate (see lightUniforms()).
struct LightUniforms {
    glm::vec3 ambient{0.35f};    ///< flat ambient colour
    glm::vec3 lightColor{0.75f}; ///< directional light colour
    bool useSh = false;          ///< light the ambient term with `sh`, not the flat `ambient`
    float shStrength = 1.0f;     ///< weight of the SH ambient (LightEstimationOptions::shStrength)
    /// Irradiance SH for the shader, OpenGL camera frame (evaluated with
    /// view-space normals): the estimate's coefficients times the cosine
    /// lobe's band factors, divided per channel by pi times the mean
    /// radiance, so sum_k sh.c[k] Y_k(n) is 1 on average and carries only the
    /// direction-dependence (the colour comes from the white balance).
    Sh9 sh{};
};

/// Estimates the scene's light from each camera frame (see the top of this file).
class LightEstimator {
public:
    /// An estimator with no frame seen yet.
    explicit LightEstimator(const LightEstimationOptions& options = {});

    /// The camera the frames come from (for mapping them onto the sphere).
    /// Without it a 60 degree horizontal field of view is assumed.
    void setCamera(const cv::Matx33d& K, cv::Size imageSize);

    /// Takes the next frame (`pixels` in `format`, Frame's storage layout)
    /// with its media time in seconds. A time not after the previous one
    /// restarts the smoothing (a seek, or the first frame).
    const LightEstimate& update(const cv::Mat& pixels, PixelFormat format, cv::Size size,
                                double time);
    /// The same for a Frame (its pixels, format, size and media time).
    const LightEstimate& update(const Frame& frame) {
        return update(frame.pixels, frame.format, frame.size, frame.mediaTime);
    }

    const LightEstimate& estimate() const { return m_estimate; }        ///< of the last update()
    const LightEstimationOptions& options() const { return m_options; } ///< as in use
    /// Uses `options` from the next update() on (the smoothing continues).
    void setOptions(const LightEstimationOptions& options);
    /// Forgets the estimate; the next frame starts afresh.
    void reset() { m_estimate = LightEstimate{}; }

    /// The frame's thumbnail (CV_32FC3, BGR 0..1) the SH came from.
    const cv::Mat& thumbnail() const { return m_thumb; }
    /// The frame on the cube faces the SH were integrated over.
    const EnvironmentFaces& environment() const { return m_env; }
    /// Milliseconds the last update() took.
    double lastMilliseconds() const { return m_ms; }

private:
    void prepare(cv::Size size, PixelFormat format);
    float sample(const cv::Mat& pixels, PixelFormat format, cv::Size size);

    LightEstimationOptions m_options;
    LightEstimate m_estimate;
    cv::Matx33d m_K = cv::Matx33d::zeros();
    cv::Size m_cameraSize;
    cv::Size m_size;
    PixelFormat m_format = PixelFormat::BGR;
    cv::Size m_grid;
    std::vector<int> m_colBlock, m_rowBlock; ///< sampled column / row -> thumbnail cell
    std::vector<float> m_sums;               ///< per cell: 3 channels + count
    cv::Mat m_thumb;
    cv::Mat m_i420; ///< continuous copy of a non-continuous I420 frame
    EnvironmentFaces m_env;
    double m_ms = 0;
};

/// Correlated colour temperature (K) of an sRGB-encoded colour (0..1),
/// McCamy's approximation from its CIE xy chromaticity; clamped to 1000..40000.
double colorTemperature(const glm::vec3& srgb);

/// The lighting for a frame: the base intensities of `options`, scaled by
/// the estimate and tinted by its illuminant (white balance) when
/// estimation is enabled and the estimate valid.
LightUniforms lightUniforms(const LightEstimationOptions& options, const LightEstimate& estimate);

/// The shadow light's direction (towards the light, world = marker
/// coordinates, z up) turned to follow an estimate (shadow.light.followestimate):
/// the azimuth about the world z axis of the estimated direction, the
/// elevation of `configured`. `view` maps world to the OpenGL camera (the
/// marker's modelMatrix). Returns `configured` (normalised) when the
/// estimate is invalid, less directional than `minDirectionality`, or points
/// straight along z.
glm::vec3 followEstimatedLight(const glm::vec3& configured, const LightEstimate& estimate,
                               const glm::mat4& view, float minDirectionality = 0.02f);

} // namespace te
