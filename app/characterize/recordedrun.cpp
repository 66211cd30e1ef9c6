#include "recordedrun.h"

#include "configjson.h"
#include "recordingreader.h"
#include "spectrumpipeline.h"

#include <filesystem>

namespace radar::characterize {

std::string reportPathOf(const std::string &path)
{
    std::error_code ec;
    auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
    return ec ? path : p.string();
}

bool loadRecordedRun(const std::string &recordingPath, characterization::AnyRun &run, std::string &error)
{
    recording::RecordingReader reader;
    if (!reader.open(recordingPath, error))
        return false;
    std::vector<recording::AnnotationRecord> notes;
    if (!reader.annotations(notes, error))
        return false;
    std::vector<std::string> texts;
    for (const auto &n : notes) {
        if (n.kind == characterization::kAnnotationKind)
            texts.push_back(n.text);
    }
    if (reader.frameCount() == 0) {
        error = recordingPath + " holds no frames, so no characterization run to analyse";
        return false;
    }
    Frame first;
    if (!reader.readFrame(0, first, error))
        return false;
    // The run's configuration is the one its frames were taken with (the live report's
    // CONFigure:ALL? at the start, under the lock held for the whole run).
    const recording::ConfigRecord *config = reader.config(first.configId);
    if (!config) {
        error = recordingPath + " lacks configuration " + std::to_string(first.configId) + " of its first frame";
        return false;
    }
    characterization::RunContext context;
    context.idn = reader.session().idn;
    context.configJson = config->json;
    const auto errors = fromJsonText(config->json, RadarConfig{}, context.config,
                                     "configuration " + std::to_string(first.configId) + " of the recording");
    if (!errors.empty()) {
        error = errors.front().message;
        return false;
    }
    SpectrumPipeline spectra; // the live run's path: the same spectra, bit for bit
    std::string frameError;
    const characterization::FrameLookup lookup = [&](std::uint64_t seq, Frame &out) {
        Frame f;
        if (!reader.readFrameBySeq(seq, f, frameError))
            return false;
        const recording::ConfigRecord *c = reader.config(f.configId);
        return c && spectra.toSpectrumFrame(f, c->json, out, frameError);
    };
    if (characterization::rebuildRun(texts, context, lookup, run, error))
        return true;
    if (!frameError.empty())
        error += " (" + frameError + ")";
    return false;
}

} // namespace radar::characterize
