// libFuzzer target: arbitrary bytes as a configuration document, the way CONF:ALL, presets and
// a recording's stored config reach core: core's parseJson() (never throws, caps nesting), then
// fromJson(). Bad input is refused with a reason and leaves the configuration unchanged; what
// is accepted survives the round trip through toJson().

#include "configjson.h"
#include "jsonparse.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void finding(const char *what)
{
    std::fprintf(stderr, "configjson_fuzzer: %s\n", what);
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::string text(reinterpret_cast<const char *>(data), size);
    nlohmann::json j;
    std::string error;
    if (!radar::parseJson(text, j, error, {.root = "CONF:ALL"})) {
        if (error.empty())
            finding("a document was refused without a reason");
        return 0;
    }
    (void)radar::describeJson(j); // what error messages show of a value: any value, any depth
    const radar::RadarConfig base;
    radar::RadarConfig out;
    out.adc.samples = base.adc.samples + 1; // a marker: a refusal must leave `out` untouched
    auto errors = radar::fromJson(j, base, out);
    if (!errors.empty()) {
        if (out.adc.samples != base.adc.samples + 1)
            finding("a refused configuration changed the output");
        return 0;
    }
    // Accepted: its JSON form must read back as the same configuration.
    radar::RadarConfig again;
    if (!radar::fromJson(radar::toJson(out), base, again).empty() || radar::toJson(again) != radar::toJson(out))
        finding("an accepted configuration does not survive toJson/fromJson");
    return 0;
}
