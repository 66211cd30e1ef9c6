#pragma once
// The time a ReplaySource paces itself by. Injectable so that tests (and a simulated lab) drive
// replay with a manual clock instead of sleeping.

#include <chrono>
#include <cstdint>
#include <thread>

namespace radar::recording {

class ReplayClock {
public:
    virtual ~ReplayClock() = default;
    virtual std::int64_t nowNs() const = 0;     // monotonic, any origin
    virtual void sleepForNs(std::int64_t ns) = 0;
};

class SteadyReplayClock final : public ReplayClock {
public:
    std::int64_t nowNs() const override
    {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }
    void sleepForNs(std::int64_t ns) override
    {
        if (ns > 0)
            std::this_thread::sleep_for(std::chrono::nanoseconds(ns));
    }
};

} // namespace radar::recording
