#include <cmath>
#include <optional>
#include <thirdeye/config/Binder.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <vector>

namespace te {

namespace {

bool isPowerOfTwo(std::int64_t n) {
    return n > 0 && (n & (n - 1)) == 0;
}

std::optional<std::string> mapSizeCheck(const Value& v) {
    if (isPowerOfTwo(v.asInt()))
        return std::nullopt;
    return "must be a power of two: 512, 1024, 2048 or 4096";
}

std::optional<std::string> cubeSizeCheck(const Value& v) {
    if (isPowerOfTwo(v.asInt()))
        return std::nullopt;
    return "must be a power of two: 16, 32, 64, 128, 256, 512, 1024 or 2048";
}

std::optional<std::string> threeValues(const Value& v) {
    const std::size_t n = v.isList() ? v.asList().size() : 1;
    if (n == 3)
        return std::nullopt;
    return "needs 3 values (x, y, z), got " + std::to_string(n);
}

std::optional<std::string> twoValues(const Value& v) {
    const std::size_t n = v.isList() ? v.asList().size() : 1;
    if (n == 2)
        return std::nullopt;
    return "needs 2 values, got " + std::to_string(n);
}

} // namespace

// glm vectors as lists of floats (validated to their length by the schema).
template <glm::length_t N>
struct BindTraits<glm::vec<N, float>> {
    static constexpr ValueType type = ValueType::List, elementType = ValueType::Float;
    static Value toValue(const glm::vec<N, float>& v) {
        std::vector<float> list(static_cast<std::size_t>(N));
        for (glm::length_t i = 0; i < N; ++i)
            list[static_cast<std::size_t>(i)] = v[i];
        return BindTraits<std::vector<float>>::toValue(list);
    }
    static glm::vec<N, float> read(const ParameterList& pl, std::string_view path) {
        const auto v = BindTraits<std::vector<float>>::read(pl, path);
        glm::vec<N, float> out{};
        for (glm::length_t i = 0; i < N; ++i)
            out[i] = v.at(static_cast<std::size_t>(i));
        return out;
    }
};

void describe(Binder& b, ShadowOptions& sh) {
    auto s = b.group("shadow", "Shadows of virtual objects, cast on each other and on the real "
                               "surface through an invisible shadow catcher (docs/effects.md)");
    s.field("enabled", &sh.enabled, "Render shadows");
    s.field("mapsize", &sh.mapSize,
            "Side of the shadow map (larger: sharper, less aliasing, slower)")
        .range(512, 4096)
        .unit("texels")
        .validate(mapSizeCheck, "a power of two: 512, 1024, 2048 or 4096");
    s.field("filter", &sh.filter,
            "Shadow edge filtering: none (hard, aliased), pcf (grid of taps), poisson "
            "(Poisson-disk soft shadows)");
    s.field("pcf.radius", &sh.pcfRadius, "pcf: kernel radius; (2r+1)^2 taps")
        .range(1, 4)
        .unit("texels");
    s.field("poisson.samples", &sh.poissonSamples, "poisson: number of taps").range(4, 64);
    s.field("poisson.radius", &sh.poissonRadius,
            "poisson: radius of the disk of taps, the width of the soft edge (wider: softer)")
        .range(0.00001, 1)
        .unit("m");
    s.field("poisson.rotate", &sh.poissonRotate,
            "poisson: rotate the disk per pixel (fine noise instead of banding)");
    s.field("bias", &sh.bias,
            "Constant depth bias against shadow acne (too large: shadows detach from their "
            "object)")
        .range(0, 20)
        .unit("texels");
    s.field("slopebias", &sh.slopeBias,
            "Extra depth bias times the tangent of the light's angle of incidence")
        .range(0, 20)
        .unit("texels");
    s.field("normaloffset", &sh.normalOffset,
            "Receiver points moved along their normal before the depth test")
        .range(0, 20)
        .unit("texels");
    s.field("color", &sh.color, "Shadow colour blended over the camera image: r, g, b in 0..1")
        .range(0, 1)
        .validate(threeValues, "3 values");
    s.field("opacity", &sh.opacity,
            "Shadow opacity over the camera image (below 1 keeps the real surface visible)")
        .range(0, 1);

    auto l = s.group("light", "The light that casts the shadows (marker coordinates: x right, y "
                              "up the marker, z out of the table)");
    l.field("type", &sh.light.type,
            "directional (parallel rays, like the sun) or spot (a cone from a point)");
    l.field("direction", &sh.light.direction,
            "directional: direction towards the light (normalised)")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                if (auto bad = threeValues(v))
                    return bad;
                double n = 0;
                for (const auto& e : v.asList()) {
                    const double d =
                        e.type() == ValueType::Int ? static_cast<double>(e.asInt()) : e.asFloat();
                    n += d * d;
                }
                if (n < 1e-12)
                    return "must not be the zero vector";
                return std::nullopt;
            },
            "3 values, not all 0");
    l.field("position", &sh.light.position, "spot: position of the light")
        .unit("m")
        .validate(threeValues, "3 values");
    l.field("target", &sh.light.target, "spot: the point the light aims at")
        .unit("m")
        .validate(threeValues, "3 values");
    l.field("angle", &sh.light.angle, "spot: half-angle of the light cone")
        .range(1, 80)
        .unit("deg");
    l.field("followestimate", &sh.followEstimate,
            "Turn the light towards the direction estimated from the image (light.sh): azimuth "
            "from the estimate, elevation as configured");

    auto c = s.group("catcher", "Invisible plane standing in for the real surface: drawn only "
                                "where it is in shadow, blended over the camera image");
    c.field("enabled", &sh.catcherEnabled, "Cast shadows onto the real surface");
    c.field("size", &sh.catcherSize, "Width (x) and depth (y) of the plane")
        .range(0.001, 1000)
        .unit("m")
        .validate(twoValues, "2 values");
    c.field("offset", &sh.catcherOffset,
            "Centre of the plane relative to the marker centre (z: height above it)")
        .unit("m")
        .validate(threeValues, "3 values");
    c.field("fromboard", &sh.catcherFromBoard,
            "Size the plane to the tracked board's extent (tracker.board) instead of "
            "shadow.catcher.size");
    c.field("margin", &sh.catcherMargin, "Added on every side of the board's extent (fromboard)")
        .range(0, 100)
        .unit("m");
}

void describe(Binder& b, RefractionOptions& rf) {
    auto r = b.group("refraction", "Transparent and reflective virtual objects in front of the "
                                   "camera image (docs/effects.md)");
    r.field("mode", &rf.mode,
            "What is seen through the object: screen (the camera image, refracted offset clamped "
            "inside it) or cubemap (an environment cube made from the camera image)");
    r.field("index", &rf.index,
            "Ratio of indices of refraction n_outside / n_inside (refract()'s eta): 1 = no "
            "bending, 0.75 water, 0.67 glass")
        .validate(
            [](const Value& v) -> std::optional<std::string> {
                const double d =
                    v.type() == ValueType::Int ? static_cast<double>(v.asInt()) : v.asFloat();
                if (d > 0 && d <= 4)
                    return std::nullopt;
                return "must be greater than 0 and at most 4 (1 = no bending, 0.67 = glass)";
            },
            "greater than 0, at most 4");
    r.field("depth", &rf.depth,
            "screen: distance along the refracted ray to the surface seen through the object")
        .range(0, 100)
        .unit("m");
    r.field("reflection", &rf.reflection,
            "Add the environment's reflection, weighted by the Fresnel equations");
    r.field("reflectivity", &rf.reflectivity, "Scale of the Fresnel reflectance").range(0, 1);
    r.field("tint", &rf.tint,
            "Colour of the material multiplied into the refracted light: r, g, b in 0..1")
        .range(0, 1)
        .validate(threeValues, "3 values");
    r.field("cubemap.size", &rf.cubeSize,
            "Face size of the environment cube built from the camera image")
        .range(16, 2048)
        .unit("texels")
        .validate(cubeSizeCheck, "a power of two: 16 ... 2048");
}

void describe(Binder& b, LightEstimationOptions& li) {
    auto l = b.group("light", "The virtual light and its estimate from the camera image: ambient "
                              "intensity from the mean luma, colour temperature, spherical "
                              "harmonics");
    l.field("estimate", &li.enabled,
            "Estimate the light from each frame (false: the base intensities below, unscaled)");
    l.field("ambient", &li.ambient, "Base ambient intensity of the virtual light").range(0, 4);
    l.field("diffuse", &li.diffuse, "Base intensity of the directional (shadow-casting) light")
        .range(0, 4);
    l.field("smoothing", &li.smoothing,
            "Time constant of the smoothing of the estimate over frames (0 = none)")
        .range(0, 60)
        .unit("s");
    l.field("reference", &li.reference,
            "Mean luma (0..1) of a frame that leaves the virtual light unscaled")
        .range(0.01, 1);
    l.field("minscale", &li.minScale, "Lowest intensity scale").range(0, 10);
    l.field("maxscale", &li.maxScale, "Highest intensity scale").range(0, 10);
    if (b.reading() && li.minScale > li.maxScale)
        throw Error("light.minscale (" + std::to_string(li.minScale) +
                    ") is larger than light.maxscale (" + std::to_string(li.maxScale) +
                    "): make minscale <= maxscale");
    l.field("stride", &li.stride, "Sample every stride-th pixel in x and y")
        .range(1, 64)
        .unit("px");
    l.field("whitebalance", &li.whiteBalance,
            "Tint the virtual light with the illuminant colour estimated from the frame "
            "(grey world)");
    l.field("sh.enabled", &li.sphericalHarmonics,
            "Ambient light from second-order spherical harmonics of the frame mapped onto an "
            "environment sphere, and the dominant light direction from them");
    l.field("sh.strength", &li.shStrength,
            "Weight of the SH ambient against the flat ambient (0 = flat only)")
        .range(0, 4);
    l.field("sh.gridwidth", &li.gridWidth,
            "Width of the thumbnail of the frame the SH are computed from")
        .range(4, 512)
        .unit("px");
    l.field("sh.facesize", &li.faceSize, "Cube face size of the SH integral")
        .range(4, 128)
        .unit("texels");
}

void describe(Binder& b, EffectsOptions& o) {
    describe(b, o.shadow);
    describe(b, o.refraction);
    describe(b, o.light);
}

void declareEffectsParameters(Schema& s) {
    declareOptions<EffectsOptions>(s);
}

ShadowOptions shadowOptions(const ParameterList& pl) {
    return readOptions<ShadowOptions>(pl);
}

RefractionOptions refractionOptions(const ParameterList& pl) {
    return readOptions<RefractionOptions>(pl);
}

LightEstimationOptions lightEstimationOptions(const ParameterList& pl) {
    return readOptions<LightEstimationOptions>(pl);
}

EffectsOptions effectsOptions(const ParameterList& pl) {
    return readOptions<EffectsOptions>(pl);
}

void storeEffectsOptions(const EffectsOptions& options, ParameterList& pl) {
    storeOptions(options, pl);
}

} // namespace te
