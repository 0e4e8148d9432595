// Fuzzes what happens after parsing: --set overrides, validation against a
// schema (unknown keys with suggestions, types, ranges, choices), defaults
// and typed reads. Any input must end in success or te::Error — never a
// crash, a leak, a hang or another exception type.
#include <cstdint>
#include <string>
#include <string_view>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

const te::Schema& schema() {
    static const te::Schema s = [] {
        te::Schema d;
        d.group("input", "Frames");
        d.add("input.mode", "camera", "Source").oneOf({"camera", "video", "image"});
        d.add("input.size.width", 1920, "Width").range(16, 16384).unit("px");
        d.add("input.fps", 30.0, "Rate").atLeast(0);
        d.add("input.imagelist", te::Value::List{"a.jpg"}, "Images");
        d.addList("weights", te::ValueType::Float, {}, "Weights").range(0, 1);
        d.add("flag", false, "A flag");
        d.add("tile", 64, "Tile")
            .validate(
                [](const te::Value& v) -> std::optional<std::string> {
                    if (v.asInt() % 2 != 0)
                        return std::string("must be even");
                    return std::nullopt;
                },
                "even");
        d.allowAnyUnder("demo");
        return d;
    }();
    return s;
}

template <class T>
void tryGet(const te::ParameterList& pl, const std::string& key) {
    try {
        (void)pl.get<T>(key);
    } catch (const te::Error&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // First line: a --set argument; the rest: a file.
    const auto nl = text.find('\n');
    const std::string_view assignment = text.substr(0, nl);
    const std::string_view file = nl == std::string_view::npos ? "" : text.substr(nl + 1);
    te::ParameterList pl;
    try {
        pl.loadString(file, "fuzz.plf");
    } catch (const te::Error&) {
    }
    try {
        pl.applyOverride(assignment);
    } catch (const te::Error&) {
    }
    try {
        schema().validate(pl);
        schema().applyDefaults(pl);
        for (const auto& p : schema().params())
            (void)pl.value(p.path);
    } catch (const te::Error&) {
    }
    for (const auto& key : pl.keys()) {
        tryGet<int>(pl, key);
        tryGet<std::int64_t>(pl, key);
        tryGet<float>(pl, key);
        tryGet<double>(pl, key);
        tryGet<bool>(pl, key);
        tryGet<std::string>(pl, key);
        tryGet<std::vector<float>>(pl, key);
        tryGet<std::vector<bool>>(pl, key);
        tryGet<std::vector<int>>(pl, key);
    }
    return 0;
}
