#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <thirdeye/core/Stats.hpp>
#include <thirdeye/effects/LightEstimator.hpp>

namespace te {

namespace {

constexpr double kPi = 3.14159265358979323846;

float luma601(float r, float g, float b) {
    return 0.299f * r + 0.587f * g + 0.114f * b;
}

// BT.601 limited range, as shaders/yuv.glsl and the input module.
glm::vec3 yuvToRgb(float y, float u, float v) {
    const float c = 1.164383f * std::max(y - 16.0f, 0.0f);
    const float d = u - 128.0f, e = v - 128.0f;
    glm::vec3 rgb(c + 1.596027f * e, c - 0.391762f * d - 0.812968f * e, c + 2.017232f * d);
    return glm::clamp(rgb / 255.0f, glm::vec3(0.0f), glm::vec3(1.0f));
}

float yToLuma(float y) {
    return std::clamp((y - 16.0f) / 219.0f, 0.0f, 1.0f);
}

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

} // namespace

double colorTemperature(const glm::vec3& srgb) {
    const double r = srgbToLinear(std::clamp<double>(srgb.r, 0, 1));
    const double g = srgbToLinear(std::clamp<double>(srgb.g, 0, 1));
    const double b = srgbToLinear(std::clamp<double>(srgb.b, 0, 1));
    // Linear sRGB (D65) -> CIE XYZ.
    const double X = 0.4124 * r + 0.3576 * g + 0.1805 * b;
    const double Y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const double Z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
    const double sum = X + Y + Z;
    if (sum < 1e-9)
        return 6504.0;
    const double x = X / sum, y = Y / sum;
    if (std::abs(0.1858 - y) < 1e-9)
        return 40000.0;
    const double n = (x - 0.3320) / (0.1858 - y);
    const double cct = 449.0 * n * n * n + 3525.0 * n * n + 6823.3 * n + 5520.33;
    return std::clamp(cct, 1000.0, 40000.0);
}

LightEstimator::LightEstimator(const LightEstimationOptions& options) : m_options(options) {}

void LightEstimator::setOptions(const LightEstimationOptions& options) {
    const bool resample = options.gridWidth != m_options.gridWidth ||
                          options.stride != m_options.stride ||
                          options.faceSize != m_options.faceSize;
    m_options = options;
    if (resample)
        m_size = cv::Size(); // prepare() again on the next frame
}

void LightEstimator::setCamera(const cv::Matx33d& K, cv::Size imageSize) {
    m_K = K;
    m_cameraSize = imageSize;
    m_size = cv::Size();
}

void LightEstimator::prepare(cv::Size size, PixelFormat format) {
    m_size = size;
    m_format = format;
    const int gw = std::clamp(m_options.gridWidth, 1, size.width);
    const int gh = std::clamp(
        static_cast<int>(std::lround(static_cast<double>(gw) * size.height / size.width)), 1,
        size.height);
    m_grid = cv::Size(gw, gh);
    // Every cell gets samples: the stride never exceeds a cell.
    const int sx = std::clamp(std::min(m_options.stride, size.width / gw), 1, size.width);
    const int sy = std::clamp(std::min(m_options.stride, size.height / gh), 1, size.height);
    m_colBlock.clear();
    for (int x = sx / 2; x < size.width; x += sx)
        m_colBlock.push_back(x);
    m_rowBlock.clear();
    for (int y = sy / 2; y < size.height; y += sy)
        m_rowBlock.push_back(y);
    m_sums.assign(static_cast<std::size_t>(gw * gh * 4), 0.0f);
    m_thumb.create(gh, gw, CV_32FC3);

    // The thumbnail's camera: the configured one scaled to the frame, then
    // to the thumbnail (pixel centres scale about pixel edges).
    cv::Matx33d K = m_K;
    cv::Size ks = m_cameraSize;
    if (ks.area() == 0 || K(0, 0) <= 0) {
        const double f = 0.5 * size.width / std::tan(30.0 * kPi / 180.0);
        K = cv::Matx33d(f, 0, 0.5 * size.width - 0.5, 0, f, 0.5 * size.height - 0.5, 0, 0, 1);
        ks = size;
    }
    const double tx = static_cast<double>(gw) / ks.width, ty = static_cast<double>(gh) / ks.height;
    const cv::Matx33d Kt(K(0, 0) * tx, 0, (K(0, 2) + 0.5) * tx - 0.5, 0, K(1, 1) * ty,
                         (K(1, 2) + 0.5) * ty - 0.5, 0, 0, 1);
    m_env.configure(Kt, m_grid, std::max(2, m_options.faceSize));
}

float LightEstimator::sample(const cv::Mat& px, PixelFormat format, cv::Size size) {
    std::fill(m_sums.begin(), m_sums.end(), 0.0f);
    const int gw = m_grid.width, gh = m_grid.height;
    const int W = size.width, H = size.height;
    double lumaSum = 0;
    std::size_t count = 0;
    const bool yuv = isYuv(format);
    // Planes of the YUV layouts (Frame.hpp: one CV_8UC1 Mat, Y on top).
    const std::uint8_t* uPlane = nullptr;
    const std::uint8_t* vPlane = nullptr;
    const cv::Mat* src = &px;
    if (format == PixelFormat::I420) {
        if (!px.isContinuous()) {
            px.copyTo(m_i420);
            src = &m_i420;
        }
        uPlane = src->data + static_cast<std::size_t>(W) * H;
        vPlane = uPlane + static_cast<std::size_t>(W / 2) * (H / 2);
    }
    for (int y : m_rowBlock) {
        const int cy = std::min(gh - 1, y * gh / H);
        const std::uint8_t* row = src->ptr<std::uint8_t>(y);
        for (int x : m_colBlock) {
            const int cx = std::min(gw - 1, x * gw / W);
            float a = 0, b = 0, c = 0; // r, g, b (or Y, U, V)
            switch (format) {
            case PixelFormat::BGR:
                c = row[3 * x], b = row[3 * x + 1], a = row[3 * x + 2];
                break;
            case PixelFormat::RGB:
                a = row[3 * x], b = row[3 * x + 1], c = row[3 * x + 2];
                break;
            case PixelFormat::BGRA:
                c = row[4 * x], b = row[4 * x + 1], a = row[4 * x + 2];
                break;
            case PixelFormat::RGBA:
                a = row[4 * x], b = row[4 * x + 1], c = row[4 * x + 2];
                break;
            case PixelFormat::GRAY:
                a = b = c = row[x];
                break;
            case PixelFormat::NV12:
            case PixelFormat::NV21: {
                const std::uint8_t* uv = src->ptr<std::uint8_t>(H + y / 2) + (x / 2) * 2;
                a = row[x];
                b = format == PixelFormat::NV12 ? uv[0] : uv[1];
                c = format == PixelFormat::NV12 ? uv[1] : uv[0];
                break;
            }
            case PixelFormat::I420: {
                const std::size_t o = static_cast<std::size_t>(y / 2) * (W / 2) + x / 2;
                a = row[x], b = uPlane[o], c = vPlane[o];
                break;
            }
            case PixelFormat::YUYV: {
                const std::uint8_t* p = row + (x / 2) * 4;
                a = (x % 2 == 0) ? p[0] : p[2], b = p[1], c = p[3];
                break;
            }
            }
            float* s = &m_sums[static_cast<std::size_t>((cy * gw + cx) * 4)];
            s[0] += a, s[1] += b, s[2] += c, s[3] += 1.0f;
            lumaSum += yuv ? yToLuma(a) : luma601(a, b, c) / 255.0f;
            ++count;
        }
    }
    for (int j = 0; j < gh; ++j) {
        auto* out = m_thumb.ptr<cv::Vec3f>(j);
        for (int i = 0; i < gw; ++i) {
            const float* s = &m_sums[static_cast<std::size_t>((j * gw + i) * 4)];
            const float n = std::max(s[3], 1.0f);
            glm::vec3 rgb = yuv ? yuvToRgb(s[0] / n, s[1] / n, s[2] / n)
                                : glm::vec3(s[0], s[1], s[2]) / (255.0f * n);
            out[i] = cv::Vec3f(rgb.b, rgb.g, rgb.r);
        }
    }
    return count ? static_cast<float>(lumaSum / static_cast<double>(count)) : 0.0f;
}

const LightEstimate& LightEstimator::update(const cv::Mat& pixels, PixelFormat format,
                                            cv::Size size, double time) {
    const double start = nowSeconds();
    assert(pixels.size() == storageSize(format, size) && pixels.type() == storageType(format));
    if (size != m_size || format != m_format || m_grid.area() == 0)
        prepare(size, format);
    const float luma = sample(pixels, format, size);

    // Mean colour of the frame (display values 0..1), from the thumbnail.
    const cv::Scalar m = cv::mean(m_thumb);
    const glm::vec3 meanColor(static_cast<float>(m[2]), static_cast<float>(m[1]),
                              static_cast<float>(m[0]));
    Sh9 sh{};
    if (m_options.sphericalHarmonics) {
        m_env.build(m_thumb);
        sh = projectCube(m_env.faces());
    }

    LightEstimate& e = m_estimate;
    const double dt = time - e.time;
    float alpha = 1.0f; // weight of the new frame
    if (e.valid && dt > 0 && m_options.smoothing > 0)
        alpha = static_cast<float>(1.0 - std::exp(-dt / m_options.smoothing));
    if (!e.valid || dt <= 0)
        alpha = 1.0f;
    e.frameLuma = luma;
    e.intensity += alpha * (luma - e.intensity);
    e.meanColor += alpha * (meanColor - e.meanColor);
    for (std::size_t k = 0; k < 9; ++k)
        e.sh.c[k] += alpha * (sh.c[k] - e.sh.c[k]);
    e.time = time;
    e.valid = true;

    e.scale = std::clamp(e.intensity / std::max(m_options.reference, 1e-6f), m_options.minScale,
                         m_options.maxScale);
    const float y = luma601(e.meanColor.r, e.meanColor.g, e.meanColor.b);
    e.illuminant = y > 1e-4f ? glm::clamp(e.meanColor / y, glm::vec3(0.25f), glm::vec3(4.0f))
                             : glm::vec3(1.0f);
    e.colorTemperature = colorTemperature(e.meanColor);
    if (m_options.sphericalHarmonics) {
        const glm::vec3 d = dominantDirection(e.sh);
        e.direction = (d.x == 0 && d.y == 0 && d.z == 0) ? glm::vec3(0, 0, 1) : d;
        e.directionality = directionality(e.sh);
    } else {
        e.direction = glm::vec3(0, 0, 1);
        e.directionality = 0;
    }
    m_ms = (nowSeconds() - start) * 1000.0;
    return e;
}

LightUniforms lightUniforms(const LightEstimationOptions& o, const LightEstimate& e) {
    LightUniforms u;
    const bool use = o.enabled && e.valid;
    const float scale = use ? e.scale : 1.0f;
    const glm::vec3 tint = (use && o.whiteBalance) ? e.illuminant : glm::vec3(1.0f);
    u.ambient = o.ambient * scale * tint;
    u.lightColor = o.diffuse * scale * tint;
    u.shStrength = o.shStrength;
    u.useSh = use && o.sphericalHarmonics && o.shStrength > 0;
    if (u.useSh) {
        constexpr float kBand[3] = {static_cast<float>(kPi), static_cast<float>(2 * kPi / 3),
                                    static_cast<float>(kPi / 4)};
        // Mean radiance per channel: c0 * Y00.
        const glm::vec3 mean = e.sh.c[0] * 0.282095f;
        const glm::vec3 norm(mean.r > 1e-6f ? 1.0f / (static_cast<float>(kPi) * mean.r) : 0.0f,
                             mean.g > 1e-6f ? 1.0f / (static_cast<float>(kPi) * mean.g) : 0.0f,
                             mean.b > 1e-6f ? 1.0f / (static_cast<float>(kPi) * mean.b) : 0.0f);
        if (norm.r == 0 || norm.g == 0 || norm.b == 0) {
            u.useSh = false; // a black frame: nothing to shape the ambient with
        } else {
            for (std::size_t k = 0; k < 9; ++k) {
                const float band = kBand[k == 0 ? 0 : (k < 4 ? 1 : 2)];
                u.sh.c[k] = e.sh.c[k] * band * norm;
            }
        }
    }
    return u;
}

glm::vec3 followEstimatedLight(const glm::vec3& configured, const LightEstimate& e,
                               const glm::mat4& view, float minDirectionality) {
    const float len = std::sqrt(glm::dot(configured, configured));
    const glm::vec3 c = len > 0 ? configured / len : glm::vec3(0, 0, 1);
    if (!e.valid || e.directionality < minDirectionality)
        return c;
    // Camera -> world: the inverse (transpose) of the view's rotation.
    const glm::vec3 d = glm::transpose(glm::mat3(view)) * e.direction;
    const float h = std::sqrt(d.x * d.x + d.y * d.y);
    const float horizontal = std::sqrt(std::max(0.0f, 1.0f - c.z * c.z));
    if (h < 1e-3f || horizontal < 1e-3f)
        return c;
    return {d.x / h * horizontal, d.y / h * horizontal, c.z};
}

} // namespace te
