// libFuzzer target: arbitrary bytes as a scene document (SIM:SCEN, --scene, the workbench's
// scene files). The parser must refuse bad input with an error naming its JSON path and never
// throw, crash or accept a scene the simulator cannot use.

#include "scene.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::string text(reinterpret_cast<const char *>(data), size);
    radar::sim::Scene scene;
    std::string error;
    // An exception escaping here is a finding: libFuzzer reports it as a crash ("deadly signal").
    bool ok = radar::sim::parseSceneText(text, scene, error);
    if (!ok && error.empty()) {
        std::fprintf(stderr, "scene refused without a reason\n");
        std::abort();
    }
    return 0;
}
