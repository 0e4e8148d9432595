// Fuzzes the .plf parser: any bytes either parse or throw te::Error — never
// crash, leak or hang — and whatever parses round-trips: toPlf() parses back
// to an equal tree and prints the same text again. A failure aborts so
// libFuzzer records the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/core/Error.hpp>

namespace {

[[noreturn]] void failure(const char* what, const std::string& a, const std::string& b) {
    std::fprintf(stderr, "plf fuzzer: %s\n--- first ---\n%s\n--- second ---\n%s\n", what, a.c_str(),
                 b.c_str());
    std::abort();
}

void roundTrip(const te::ParameterList& pl) {
    const std::string text = pl.toPlf();
    te::ParameterList again;
    try {
        again = te::ParameterList::fromString(text, "round-trip");
    } catch (const te::Error& e) {
        failure("toPlf() output does not parse", text, e.what());
    }
    if (!(again == pl))
        failure("toPlf() output parses to a different tree", text, again.toPlf());
    if (again.toPlf() != text)
        failure("toPlf() is not stable", text, again.toPlf());
    // Reading every key through the public API must not throw anything but te::Error.
    for (const auto& key : pl.keys()) {
        if (!pl.has(key))
            failure("keys() lists a missing key", key, text);
        (void)pl.locationOf(key);
        try {
            (void)pl.get<std::vector<std::string>>(key);
        } catch (const te::Error&) {
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        roundTrip(te::ParameterList::fromString(text, "fuzz.plf"));
    } catch (const te::Error&) {
        // Rejected input: the message was built (quoting the line) without crashing.
    }
    // The same bytes as a value (what --set and Value::fromPlf parse).
    try {
        const te::Value v = te::Value::fromPlf(text, "fuzz");
        const std::string written = v.toPlf();
        if (!(te::Value::fromPlf(written, "round-trip") == v))
            failure("Value::toPlf() reads back different", std::string(text), written);
    } catch (const te::Error&) {
    }
    return 0;
}
