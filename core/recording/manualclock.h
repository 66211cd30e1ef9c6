#pragma once
// A ReplayClock that moves only when told to: sleeping advances it at once. For tests and for
// driving a replay step by step.

#include "replayclock.h"

#include <atomic>

namespace radar::recording {

class ManualClock final : public ReplayClock {
public:
    explicit ManualClock(std::int64_t startNs = 0) : m_now(startNs) {}
    std::int64_t nowNs() const override { return m_now.load(); }
    void sleepForNs(std::int64_t ns) override { advance(ns); }
    void advance(std::int64_t ns)
    {
        if (ns > 0)
            m_now += ns;
    }
    void set(std::int64_t ns) { m_now = ns; }

private:
    std::atomic<std::int64_t> m_now;
};

} // namespace radar::recording
