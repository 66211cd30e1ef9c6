#pragma once
// Backend "replay": serves a recording (core/recording's ReplaySource) through the protocol, as
// if it were the live radar: its IF frames at their recorded pace (or as fast as possible),
// each with its recorded configuration, pose and device angles, looping at the end. The
// configuration cannot be changed (-221); there are no motion devices (-241). Recorded time jumps
// (a step back, or a gap beyond ReplaySource::kMaxStepNs) are served as one frame period, and
// the first one is logged to stderr.

#include "backend.h"

#include <map>
#include <memory>
#include <string>

namespace radar::recording {
class ReplaySource;
}

namespace radar::server {

class ReplayBackend : public Backend {
public:
    ReplayBackend(std::string path, bool fast);
    ~ReplayBackend() override;
    std::string model() const override { return "Lambda-REPLAY"; }
    std::string serial() const override { return "REPLAY0001"; }
    bool open(std::string &error) override;
    bool configure(const RadarConfig &, const DerivedParams &, std::string &) override { return true; }
    bool acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error) override;
    bool needsPacing() const override { return false; } // the replay source keeps the recorded pace
    bool fixedConfiguration() const override { return true; }

private:
    bool configOf(std::uint32_t recordedId, RadarConfig &out, std::string &error);
    void logNoticeOnce();

    std::string m_path;
    bool m_fast;
    std::unique_ptr<recording::ReplaySource> m_source;
    std::map<std::uint32_t, RadarConfig> m_configs; // recorded config_id -> configuration
    bool m_noticeLogged = false;
};

} // namespace radar::server
