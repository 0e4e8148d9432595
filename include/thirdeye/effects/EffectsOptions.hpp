// EffectsOptions: the configuration of the AR light effects — `shadow`
// (shadow mapping and the shadow catcher, thesis §6.1.1), `refraction`
// (refract()/reflect() against the camera image, thesis §3.5 and §6.1.2) and
// `light` (light estimated from the camera frame, thesis §6.2.2) — as plain
// structs with documented defaults, the schema that declares every key and
// the readers that fill the structs from a validated ParameterList.
//
// World coordinates of the effects are the coordinates of the marker (or
// board) the virtual content stands on: origin at its centre, x right, y up
// the printed marker, z out of the table, metres (tracker.patternwidth units).
//
//   shadow = { mapsize = 2048; filter = poisson; opacity = 0.6;
//              light = { direction = -0.5, 0.45, 1.0; } }
//   refraction = { mode = screen; index = 0.67; }
//
//   te::Schema s; te::declareEffectsParameters(s);
//   te::EffectsOptions o = te::effectsOptions(pl);   // pl validated against s
//
// Bad values are the Schema's errors, naming the key and what is allowed:
// a shadow map size that is not a power of two, an index ratio <= 0, an
// unknown filter name.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/EnumNames.hpp>

namespace te {

enum class ShadowFilter { None, Pcf, Poisson };
template <>
struct EnumNames<ShadowFilter> {
    static constexpr const char* kind = "shadow filter";
    static constexpr EnumName<ShadowFilter> table[] = {{ShadowFilter::None, "none"},
                                                       {ShadowFilter::Pcf, "pcf"},
                                                       {ShadowFilter::Poisson, "poisson"}};
};
/// "none", "pcf", "poisson"; throws te::Error listing them.
inline ShadowFilter shadowFilterFromString(const std::string& name) {
    return fromString<ShadowFilter>(name);
}

enum class LightType { Directional, Spot };
template <>
struct EnumNames<LightType> {
    static constexpr const char* kind = "light type";
    static constexpr EnumName<LightType> table[] = {{LightType::Directional, "directional"},
                                                    {LightType::Spot, "spot"}};
};
/// "directional", "spot"; throws te::Error listing them.
inline LightType lightTypeFromString(const std::string& name) {
    return fromString<LightType>(name);
}

enum class RefractionMode { Screen, Cubemap };
template <>
struct EnumNames<RefractionMode> {
    static constexpr const char* kind = "refraction mode";
    static constexpr EnumName<RefractionMode> table[] = {{RefractionMode::Screen, "screen"},
                                                         {RefractionMode::Cubemap, "cubemap"}};
};
/// "screen", "cubemap"; throws te::Error listing them.
inline RefractionMode refractionModeFromString(const std::string& name) {
    return fromString<RefractionMode>(name);
}

/// The light that casts shadows (world coordinates, see above).
struct ShadowLight {
    LightType type = LightType::Directional; ///< directional (sun-like) or spot
    /// Directional: direction towards the light (normalised when used).
    glm::vec3 direction{-0.5f, 0.45f, 1.0f};
    /// Spot: where the light is and where it points, m.
    glm::vec3 position{-0.15f, -0.1f, 0.3f};
    glm::vec3 target{0.0f, 0.0f, 0.0f}; ///< spot: the point it aims at, m
    float angle = 40.0f;                ///< spot: half-angle of the cone, degrees
};

/// Shadows cast onto the real surface (shadow.*).
struct ShadowOptions {
    bool enabled = true; ///< draw the shadow at all
    ShadowLight light{}; ///< the light that casts it
    /// The shadow follows the direction estimated from the image (light.*):
    /// its azimuth comes from the estimate, its elevation stays the configured one.
    bool followEstimate = false;
    int mapSize = 2048; ///< shadow map side, texels: a power of two, 512..4096
    ShadowFilter filter = ShadowFilter::Poisson; ///< how the shadow edge is softened
    int pcfRadius = 1;                           ///< pcf: (2r+1)^2 taps
    int poissonSamples = 16;                     ///< poisson: taps from a Poisson disk
    float poissonRadius = 0.004f;      ///< poisson: disk radius, m: the width of the soft edge
    bool poissonRotate = true;         ///< rotate the disk per pixel (noise instead of banding)
    float bias = 1.0f;                 ///< constant depth bias, texels
    float slopeBias = 1.5f;            ///< extra bias x tan(angle of incidence), texels
    float normalOffset = 1.0f;         ///< receiver moved along its normal, texels
    glm::vec3 color{0.0f, 0.0f, 0.0f}; ///< shadow colour over the camera image
    float opacity = 0.6f;              ///< shadow opacity (below 1: the table stays visible)
    /// Shadow catcher: the invisible plane standing in for the real surface.
    bool catcherEnabled = true;
    glm::vec2 catcherSize{0.5f, 0.4f};         ///< width (x) and depth (y), m
    glm::vec3 catcherOffset{0.0f, 0.0f, 0.0f}; ///< centre relative to the marker, m
    bool catcherFromBoard = false;             ///< take the size from the tracked board's extent
    float catcherMargin = 0.0f;                ///< added around a board's extent, m
};

/// A transparent, refracting object (refraction.*).
struct RefractionOptions {
    RefractionMode mode = RefractionMode::Screen; ///< what the refracted rays look up
    /// Ratio of indices of refraction n_outside / n_inside (GLSL refract()'s
    /// eta): 1 = no bending (invisible object), 0.75 water, 0.67 glass.
    float index = 0.67f;
    /// Screen mode: distance along the refracted ray to the surface seen
    /// through the object, m (how far the image shifts).
    float depth = 0.05f;
    bool reflection = true;           ///< add the environment's reflection with a Fresnel mix
    float reflectivity = 1.0f;        ///< scales the Fresnel reflectance (0..1)
    glm::vec3 tint{1.0f, 1.0f, 1.0f}; ///< colour of the transparent material
    int cubeSize = 256;               ///< environment cube face size, texels (power of two)
};

/// Light estimated from the camera image (light.*).
struct LightEstimationOptions {
    bool enabled = true;            ///< estimate from each frame (false: the fixed light below)
    float ambient = 0.35f;          ///< base ambient intensity of the virtual light
    float diffuse = 0.75f;          ///< base directional intensity
    float smoothing = 0.5f;         ///< time constant of the exponential smoothing, s (0 = none)
    float reference = 0.45f;        ///< mean luma (0..1) at which the lighting is not scaled
    float minScale = 0.1f;          ///< the intensity scale is clamped to minScale..maxScale
    float maxScale = 2.0f;          ///< see minScale
    int stride = 4;                 ///< sample every stride-th pixel in x and y
    bool whiteBalance = true;       ///< tint the virtual light with the estimated illuminant colour
    bool sphericalHarmonics = true; ///< ambient from second-order SH of the frame
    float shStrength = 1.0f;        ///< weight of the SH ambient (0 = flat ambient)
    int gridWidth = 32;             ///< thumbnail width the SH are computed from, px
    int faceSize = 16;              ///< environment cube face size for the SH integral
};

/// All effect settings of a configuration.
struct EffectsOptions {
    ShadowOptions shadow{};         ///< shadow.*
    RefractionOptions refraction{}; ///< refraction.*
    LightEstimationOptions light{}; ///< light.*
};

class Binder;
/// Declare or read the shadow, refraction and light groups (see Binder.hpp).
void describe(Binder& b, ShadowOptions& options);
void describe(Binder& b, RefractionOptions& options);
void describe(Binder& b, LightEstimationOptions& options);
void describe(Binder& b, EffectsOptions& options);
/// Declares the shadow, refraction and light groups.
void declareEffectsParameters(Schema& schema);
ShadowOptions shadowOptions(const ParameterList& pl);
RefractionOptions refractionOptions(const ParameterList& pl);
LightEstimationOptions lightEstimationOptions(const ParameterList& pl);
EffectsOptions effectsOptions(const ParameterList& pl);

/// Writes `options` back into `pl` under the same keys (the tuning panel's
/// "save" and tests); the inverse of the readers above.
void storeEffectsOptions(const EffectsOptions& options, ParameterList& pl);

} // namespace te
