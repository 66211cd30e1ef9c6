#include "backend.h"

#include "fakebackend.h"
#include "installpaths.h"
#include "simbackend.h"
#include "spidevbackend.h"
#ifdef RADAR_HAVE_RECORDING
#include "replaybackend.h"
#endif

namespace radar::server {

namespace {

// /dev/spidev1.0 is the DDS; the ADC sits on the next chip select, /dev/spidev1.1.
std::string adcDevice(const std::string &dds)
{
    if (dds.size() >= 2 && dds.compare(dds.size() - 2, 2, ".0") == 0)
        return dds.substr(0, dds.size() - 2) + ".1";
    return dds + "-adc";
}

} // namespace

std::unique_ptr<Backend> makeBackend(const BackendOptions &options, std::string &error)
{
    if (options.kind == "sim") {
        const std::string def = defaultScenePath(programDir(), options.sourceDir);
        return std::make_unique<SimBackend>(options.scenePath, def);
    }
    if (options.kind == "fake")
        return std::make_unique<FakeBackend>();
    if (options.kind == "spidev")
        return std::make_unique<SpidevBackend>(std::make_unique<LinuxSpiDevice>(options.spiDevice),
                                               std::make_unique<LinuxSpiDevice>(adcDevice(options.spiDevice)));
    if (options.kind == "replay") {
#ifdef RADAR_HAVE_RECORDING
        return std::make_unique<ReplayBackend>(options.recordingPath, options.fast);
#else
        error = "backend replay is not available in this build (it needs core/recording's replay source)";
        return nullptr;
#endif
    }
    error = "unknown backend \"" + options.kind + "\"; use sim, spidev, replay or fake";
    return nullptr;
}

} // namespace radar::server
