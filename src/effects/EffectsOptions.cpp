#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/effects/EffectsOptions.hpp>
#include <vector>

namespace te {

namespace {

template <class E, std::size_t N>
E fromName(const std::string& name, const char* what, const char* const (&names)[N]) {
    std::string list;
    for (std::size_t i = 0; i < N; ++i) {
        if (name == names[i])
            return static_cast<E>(i);
        list += (i ? ", " : "") + std::string(names[i]);
    }
    throw Error(std::string("unknown ") + what + " '" + name + "' (allowed: " + list + ")");
}

constexpr const char* kFilters[] = {"none", "pcf", "poisson"};
constexpr const char* kLights[] = {"directional", "spot"};
constexpr const char* kModes[] = {"screen", "cubemap"};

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

// The float's shortest decimal form as a double, so 0.67f reads "0.67" in
// --defaults and in saved files, not 0.6700000166893005.
double clean(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    *r.ptr = '\0';
    return std::strtod(buf, nullptr);
}

Value::List list(const glm::vec3& v) {
    return {Value(clean(v.x)), Value(clean(v.y)), Value(clean(v.z))};
}
Value::List list(const glm::vec2& v) {
    return {Value(clean(v.x)), Value(clean(v.y))};
}

glm::vec3 vec3At(const ParameterList& pl, std::string_view key) {
    const auto v = pl.get<std::vector<float>>(key);
    return {v.at(0), v.at(1), v.at(2)};
}
glm::vec2 vec2At(const ParameterList& pl, std::string_view key) {
    const auto v = pl.get<std::vector<float>>(key);
    return {v.at(0), v.at(1)};
}

} // namespace

ShadowFilter shadowFilterFromString(const std::string& name) {
    return fromName<ShadowFilter>(name, "shadow filter", kFilters);
}
const char* toString(ShadowFilter f) {
    return kFilters[static_cast<int>(f)];
}
LightType lightTypeFromString(const std::string& name) {
    return fromName<LightType>(name, "light type", kLights);
}
const char* toString(LightType t) {
    return kLights[static_cast<int>(t)];
}
RefractionMode refractionModeFromString(const std::string& name) {
    return fromName<RefractionMode>(name, "refraction mode", kModes);
}
const char* toString(RefractionMode m) {
    return kModes[static_cast<int>(m)];
}

void declareEffectsParameters(Schema& s) {
    const ShadowOptions sh;
    s.group("shadow", "Shadows of virtual objects, cast on each other and on the real surface "
                      "through an invisible shadow catcher (docs/effects.md)");
    s.add("shadow.enabled", sh.enabled, "Render shadows");
    s.add("shadow.mapsize", sh.mapSize,
          "Side of the shadow map (larger: sharper, less aliasing, slower)")
        .range(512, 4096)
        .unit("texels")
        .validate(mapSizeCheck, "a power of two: 512, 1024, 2048 or 4096");
    s.add("shadow.filter", toString(sh.filter),
          "Shadow edge filtering: none (hard, aliased), pcf (grid of taps), poisson (Poisson-disk "
          "soft shadows)")
        .oneOf({"none", "pcf", "poisson"});
    s.add("shadow.pcf.radius", sh.pcfRadius, "pcf: kernel radius; (2r+1)^2 taps")
        .range(1, 4)
        .unit("texels");
    s.add("shadow.poisson.samples", sh.poissonSamples, "poisson: number of taps").range(4, 64);
    s.add("shadow.poisson.radius", clean(sh.poissonRadius),
          "poisson: radius of the disk of taps, the width of the soft edge (wider: softer)")
        .range(0.00001, 1)
        .unit("m");
    s.add("shadow.poisson.rotate", sh.poissonRotate,
          "poisson: rotate the disk per pixel (fine noise instead of banding)");
    s.add("shadow.bias", clean(sh.bias),
          "Constant depth bias against shadow acne (too large: shadows detach from their object)")
        .range(0, 20)
        .unit("texels");
    s.add("shadow.slopebias", clean(sh.slopeBias),
          "Extra depth bias times the tangent of the light's angle of incidence")
        .range(0, 20)
        .unit("texels");
    s.add("shadow.normaloffset", clean(sh.normalOffset),
          "Receiver points moved along their normal before the depth test")
        .range(0, 20)
        .unit("texels");
    s.addList("shadow.color", ValueType::Float, list(sh.color),
              "Shadow colour blended over the camera image: r, g, b in 0..1")
        .range(0, 1)
        .validate(threeValues, "3 values");
    s.add("shadow.opacity", clean(sh.opacity),
          "Shadow opacity over the camera image (below 1 keeps the real surface visible)")
        .range(0, 1);

    s.group("shadow.light", "The light that casts the shadows (marker coordinates: x right, y up "
                            "the marker, z out of the table)");
    s.add("shadow.light.type", toString(sh.light.type),
          "directional (parallel rays, like the sun) or spot (a cone from a point)")
        .oneOf({"directional", "spot"});
    s.addList("shadow.light.direction", ValueType::Float, list(sh.light.direction),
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
    s.addList("shadow.light.position", ValueType::Float, list(sh.light.position),
              "spot: position of the light")
        .unit("m")
        .validate(threeValues, "3 values");
    s.addList("shadow.light.target", ValueType::Float, list(sh.light.target),
              "spot: the point the light aims at")
        .unit("m")
        .validate(threeValues, "3 values");
    s.add("shadow.light.angle", clean(sh.light.angle), "spot: half-angle of the light cone")
        .range(1, 80)
        .unit("deg");
    s.add("shadow.light.followestimate", sh.followEstimate,
          "Turn the light towards the direction estimated from the image (light.sh): azimuth "
          "from the estimate, elevation as configured");

    s.group("shadow.catcher", "Invisible plane standing in for the real surface: drawn only where "
                              "it is in shadow, blended over the camera image");
    s.add("shadow.catcher.enabled", sh.catcherEnabled, "Cast shadows onto the real surface");
    s.addList("shadow.catcher.size", ValueType::Float, list(sh.catcherSize),
              "Width (x) and depth (y) of the plane")
        .range(0.001, 1000)
        .unit("m")
        .validate(twoValues, "2 values");
    s.addList("shadow.catcher.offset", ValueType::Float, list(sh.catcherOffset),
              "Centre of the plane relative to the marker centre (z: height above it)")
        .unit("m")
        .validate(threeValues, "3 values");
    s.add("shadow.catcher.fromboard", sh.catcherFromBoard,
          "Size the plane to the tracked board's extent (tracker.board) instead of "
          "shadow.catcher.size");
    s.add("shadow.catcher.margin", clean(sh.catcherMargin),
          "Added on every side of the board's extent (fromboard)")
        .range(0, 100)
        .unit("m");

    const RefractionOptions rf;
    s.group("refraction", "Transparent and reflective virtual objects in front of the camera "
                          "image (docs/effects.md)");
    s.add("refraction.mode", toString(rf.mode),
          "What is seen through the object: screen (the camera image, refracted offset clamped "
          "inside it) or cubemap (an environment cube made from the camera image)")
        .oneOf({"screen", "cubemap"});
    s.add("refraction.index", clean(rf.index),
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
    s.add("refraction.depth", clean(rf.depth),
          "screen: distance along the refracted ray to the surface seen through the object")
        .range(0, 100)
        .unit("m");
    s.add("refraction.reflection", rf.reflection,
          "Add the environment's reflection, weighted by the Fresnel equations");
    s.add("refraction.reflectivity", clean(rf.reflectivity), "Scale of the Fresnel reflectance")
        .range(0, 1);
    s.addList("refraction.tint", ValueType::Float, list(rf.tint),
              "Colour of the material multiplied into the refracted light: r, g, b in 0..1")
        .range(0, 1)
        .validate(threeValues, "3 values");
    s.add("refraction.cubemap.size", rf.cubeSize,
          "Face size of the environment cube built from the camera image")
        .range(16, 2048)
        .unit("texels")
        .validate(cubeSizeCheck, "a power of two: 16 ... 2048");

    const LightEstimationOptions li;
    s.group("light", "The virtual light and its estimate from the camera image: ambient "
                     "intensity from the mean luma, colour temperature, spherical harmonics");
    s.add("light.estimate", li.enabled,
          "Estimate the light from each frame (false: the base intensities below, unscaled)");
    s.add("light.ambient", clean(li.ambient), "Base ambient intensity of the virtual light")
        .range(0, 4);
    s.add("light.diffuse", clean(li.diffuse),
          "Base intensity of the directional (shadow-casting) light")
        .range(0, 4);
    s.add("light.smoothing", clean(li.smoothing),
          "Time constant of the smoothing of the estimate over frames (0 = none)")
        .range(0, 60)
        .unit("s");
    s.add("light.reference", clean(li.reference),
          "Mean luma (0..1) of a frame that leaves the virtual light unscaled")
        .range(0.01, 1);
    s.add("light.minscale", clean(li.minScale), "Lowest intensity scale").range(0, 10);
    s.add("light.maxscale", clean(li.maxScale), "Highest intensity scale").range(0, 10);
    s.add("light.stride", li.stride, "Sample every stride-th pixel in x and y")
        .range(1, 64)
        .unit("px");
    s.add("light.whitebalance", li.whiteBalance,
          "Tint the virtual light with the illuminant colour estimated from the frame "
          "(grey world)");
    s.add("light.sh.enabled", li.sphericalHarmonics,
          "Ambient light from second-order spherical harmonics of the frame mapped onto an "
          "environment sphere, and the dominant light direction from them");
    s.add("light.sh.strength", clean(li.shStrength),
          "Weight of the SH ambient against the flat ambient (0 = flat only)")
        .range(0, 4);
    s.add("light.sh.gridwidth", li.gridWidth,
          "Width of the thumbnail of the frame the SH are computed from")
        .range(4, 512)
        .unit("px");
    s.add("light.sh.facesize", li.faceSize, "Cube face size of the SH integral")
        .range(4, 128)
        .unit("texels");
}

ShadowOptions shadowOptions(const ParameterList& pl) {
    ShadowOptions o;
    o.enabled = pl.get<bool>("shadow.enabled");
    o.mapSize = pl.get<int>("shadow.mapsize");
    o.filter = shadowFilterFromString(pl.get<std::string>("shadow.filter"));
    o.pcfRadius = pl.get<int>("shadow.pcf.radius");
    o.poissonSamples = pl.get<int>("shadow.poisson.samples");
    o.poissonRadius = pl.get<float>("shadow.poisson.radius");
    o.poissonRotate = pl.get<bool>("shadow.poisson.rotate");
    o.bias = pl.get<float>("shadow.bias");
    o.slopeBias = pl.get<float>("shadow.slopebias");
    o.normalOffset = pl.get<float>("shadow.normaloffset");
    o.color = vec3At(pl, "shadow.color");
    o.opacity = pl.get<float>("shadow.opacity");
    o.light.type = lightTypeFromString(pl.get<std::string>("shadow.light.type"));
    o.light.direction = vec3At(pl, "shadow.light.direction");
    o.light.position = vec3At(pl, "shadow.light.position");
    o.light.target = vec3At(pl, "shadow.light.target");
    o.light.angle = pl.get<float>("shadow.light.angle");
    o.followEstimate = pl.get<bool>("shadow.light.followestimate");
    o.catcherEnabled = pl.get<bool>("shadow.catcher.enabled");
    o.catcherSize = vec2At(pl, "shadow.catcher.size");
    o.catcherOffset = vec3At(pl, "shadow.catcher.offset");
    o.catcherFromBoard = pl.get<bool>("shadow.catcher.fromboard");
    o.catcherMargin = pl.get<float>("shadow.catcher.margin");
    return o;
}

RefractionOptions refractionOptions(const ParameterList& pl) {
    RefractionOptions o;
    o.mode = refractionModeFromString(pl.get<std::string>("refraction.mode"));
    o.index = pl.get<float>("refraction.index");
    o.depth = pl.get<float>("refraction.depth");
    o.reflection = pl.get<bool>("refraction.reflection");
    o.reflectivity = pl.get<float>("refraction.reflectivity");
    o.tint = vec3At(pl, "refraction.tint");
    o.cubeSize = pl.get<int>("refraction.cubemap.size");
    return o;
}

LightEstimationOptions lightEstimationOptions(const ParameterList& pl) {
    LightEstimationOptions o;
    o.enabled = pl.get<bool>("light.estimate");
    o.ambient = pl.get<float>("light.ambient");
    o.diffuse = pl.get<float>("light.diffuse");
    o.smoothing = pl.get<float>("light.smoothing");
    o.reference = pl.get<float>("light.reference");
    o.minScale = pl.get<float>("light.minscale");
    o.maxScale = pl.get<float>("light.maxscale");
    if (o.minScale > o.maxScale)
        throw Error("light.minscale (" + std::to_string(o.minScale) +
                    ") is larger than light.maxscale (" + std::to_string(o.maxScale) +
                    "): make minscale <= maxscale");
    o.stride = pl.get<int>("light.stride");
    o.whiteBalance = pl.get<bool>("light.whitebalance");
    o.sphericalHarmonics = pl.get<bool>("light.sh.enabled");
    o.shStrength = pl.get<float>("light.sh.strength");
    o.gridWidth = pl.get<int>("light.sh.gridwidth");
    o.faceSize = pl.get<int>("light.sh.facesize");
    return o;
}

EffectsOptions effectsOptions(const ParameterList& pl) {
    return {shadowOptions(pl), refractionOptions(pl), lightEstimationOptions(pl)};
}

void storeEffectsOptions(const EffectsOptions& options, ParameterList& pl) {
    const ShadowOptions& sh = options.shadow;
    auto f = [](float v) { return Value(clean(v)); };
    pl.set("shadow.enabled", sh.enabled);
    pl.set("shadow.mapsize", sh.mapSize);
    pl.set("shadow.filter", toString(sh.filter));
    pl.set("shadow.pcf.radius", sh.pcfRadius);
    pl.set("shadow.poisson.samples", sh.poissonSamples);
    pl.set("shadow.poisson.radius", f(sh.poissonRadius));
    pl.set("shadow.poisson.rotate", sh.poissonRotate);
    pl.set("shadow.bias", f(sh.bias));
    pl.set("shadow.slopebias", f(sh.slopeBias));
    pl.set("shadow.normaloffset", f(sh.normalOffset));
    pl.set("shadow.color", list(sh.color));
    pl.set("shadow.opacity", f(sh.opacity));
    pl.set("shadow.light.type", toString(sh.light.type));
    pl.set("shadow.light.direction", list(sh.light.direction));
    pl.set("shadow.light.position", list(sh.light.position));
    pl.set("shadow.light.target", list(sh.light.target));
    pl.set("shadow.light.angle", f(sh.light.angle));
    pl.set("shadow.light.followestimate", sh.followEstimate);
    pl.set("shadow.catcher.enabled", sh.catcherEnabled);
    pl.set("shadow.catcher.size", list(sh.catcherSize));
    pl.set("shadow.catcher.offset", list(sh.catcherOffset));
    pl.set("shadow.catcher.fromboard", sh.catcherFromBoard);
    pl.set("shadow.catcher.margin", f(sh.catcherMargin));

    const RefractionOptions& rf = options.refraction;
    pl.set("refraction.mode", toString(rf.mode));
    pl.set("refraction.index", f(rf.index));
    pl.set("refraction.depth", f(rf.depth));
    pl.set("refraction.reflection", rf.reflection);
    pl.set("refraction.reflectivity", f(rf.reflectivity));
    pl.set("refraction.tint", list(rf.tint));
    pl.set("refraction.cubemap.size", rf.cubeSize);

    const LightEstimationOptions& li = options.light;
    pl.set("light.estimate", li.enabled);
    pl.set("light.ambient", f(li.ambient));
    pl.set("light.diffuse", f(li.diffuse));
    pl.set("light.smoothing", f(li.smoothing));
    pl.set("light.reference", f(li.reference));
    pl.set("light.minscale", f(li.minScale));
    pl.set("light.maxscale", f(li.maxScale));
    pl.set("light.stride", li.stride);
    pl.set("light.whitebalance", li.whiteBalance);
    pl.set("light.sh.enabled", li.sphericalHarmonics);
    pl.set("light.sh.strength", f(li.shStrength));
    pl.set("light.sh.gridwidth", li.gridWidth);
    pl.set("light.sh.facesize", li.faceSize);
}

} // namespace te
