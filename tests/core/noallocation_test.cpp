// The per-frame path allocates nothing once built: counted with a replaced global operator new.
#include "signalchain.h"
#include "synthetictone.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void *operator new(std::size_t size)
{
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }

using namespace radar;

TEST(NoAllocation, SteadyStateFramesAllocateNothing)
{
    for (RampProcessing ramps : {RampProcessing::WholeCapture, RampProcessing::PerRamp}) {
        for (DetectorMode mode : {DetectorMode::Max, DetectorMode::Threshold, DetectorMode::Cfar}) {
            RadarConfig c;
            c.processing.ramps = ramps;
            c.processing.padding = 2;
            c.detector.mode = mode;
            SignalChain chain(c);
            std::mt19937 rng(1);
            const auto codes = radar::test::makeCapture(288, chain.derived().sampleRateHz,
                                                        {{7000, 500, 0}, {15000, 100, 1}}, 5.0, rng);
            chain.run(codes); // the first frame may size the buffers
            const long before = g_allocations.load();
            std::size_t found = 0;
            for (int i = 0; i < 50; ++i)
                found += chain.run(codes).targets->size();
            EXPECT_EQ(g_allocations.load(), before) << toString(ramps) << " " << toString(mode);
            EXPECT_GT(found, 0u);
        }
    }
}
