#pragma once
// Backend "fake": closed-form tones (tonegenerator.h) with simulated motion devices. It needs
// nothing but core, so the server's own tests do not depend on the simulator library.

#include "backend.h"
#include "tonegenerator.h"

#include <mutex>

namespace radar::server {

class FakeBackend : public Backend {
public:
    std::string model() const override { return "Lambda-FAKE"; }
    std::string serial() const override { return "FAKE0001"; }
    bool open(std::string &) override { return true; }
    bool configure(const RadarConfig &config, const DerivedParams &derived, std::string &error) override;
    bool acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &error) override;
    bool hasMotion() const override { return true; }

    void setTargets(std::vector<ToneTarget> targets);

private:
    std::mutex m_mutex;
    ToneGenerator m_tones;
    RadarConfig m_config;
    DerivedParams m_derived;
};

} // namespace radar::server
