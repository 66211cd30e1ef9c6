#pragma once
// The recording of a radar-characterize run (docs/recording-format.md): every frame a step
// collected, with its configuration (CONFigure:ALL? / DERived? of its config_id, fetched the
// first time that id is met) and the procedure's step annotations. Seqs the run did not take
// (frames acquired while the devices moved) show as gaps between the steps.

#include "recorder.h"
#include "syncdevices.h"

#include <cstdint>
#include <map>
#include <string>

namespace radar::characterize {

class RunRecorder {
public:
    bool create(const std::string &path, const recording::SessionInfo &session, std::string &error);
    // Stores the frame, first its configuration when new; the configuration text is kept for
    // configJson().
    bool write(const Frame &frame, client::SyncDevices &devices, std::string &error);
    bool annotate(const std::string &kind, const std::string &text, std::int64_t seq, std::string &error);
    const std::string &configJson(std::uint32_t configId) const;
    bool close(std::string &error);

    const std::string &path() const { return m_path; }
    std::uint64_t framesWritten() const { return m_recorder.framesWritten(); }

private:
    recording::Recorder m_recorder;
    std::string m_path;
    std::map<std::uint32_t, std::string> m_configs;
};

} // namespace radar::characterize
