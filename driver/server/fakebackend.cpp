#include "fakebackend.h"

namespace radar::server {

bool FakeBackend::configure(const RadarConfig &config, const DerivedParams &derived, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_config = config;
    m_derived = derived;
    return true;
}

bool FakeBackend::acquire(AcquireContext &context, std::vector<std::int16_t> &codes, std::string &)
{
    std::lock_guard lock(m_mutex);
    m_tones.generate(m_config, m_derived, context.stageM, codes);
    return true;
}

void FakeBackend::setTargets(std::vector<ToneTarget> targets)
{
    std::lock_guard lock(m_mutex);
    m_tones.setTargets(std::move(targets));
}

} // namespace radar::server
