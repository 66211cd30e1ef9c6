// FFTW plans: one per length, shared, planned safely from several threads at once.
#include "fftplan.h"
#include "ifprocessor.h"
#include "synthetictone.h"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

using namespace radar;

TEST(FftPlan, ConcurrentPlanningAndExecutionGiveTheSameSpectra)
{
    // Each thread builds processors of several lengths (planning races FFTW's planner unless
    // serialised) and processes the same capture; all must agree with a reference.
    const int lengths[] = {160, 192, 224, 320, 352};
    std::vector<std::vector<float>> reference;
    for (int n : lengths) {
        RadarConfig c;
        c.adc.samples = n;
        IfProcessor p(c);
        std::mt19937 rng(1);
        reference.push_back(p.process(radar::test::makeCapture(n, p.derived().sampleRateHz, {{9000, 900, 0}}, 0, rng)).db);
    }
    std::atomic<int> mismatches{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            for (int round = 0; round < 5; ++round) {
                for (std::size_t i = 0; i < std::size(lengths); ++i) {
                    RadarConfig c;
                    c.adc.samples = lengths[(i + t) % std::size(lengths)];
                    c.processing.padding = 1 + (round + t) % 3; // new lengths planned concurrently
                    IfProcessor p(c);
                    RadarConfig plain;
                    plain.adc.samples = lengths[i];
                    IfProcessor q(plain);
                    std::mt19937 rng(1);
                    const auto &db = q.process(radar::test::makeCapture(lengths[i], q.derived().sampleRateHz, {{9000, 900, 0}}, 0, rng)).db;
                    if (db != reference[i])
                        ++mismatches;
                }
            }
        });
    }
    for (auto &th : threads)
        th.join();
    EXPECT_EQ(mismatches.load(), 0);
}

TEST(FftPlan, BuffersHaveFftwAlignmentAndZeroedContents)
{
    FftBuffer<float> b(333);
    // FFTW's own rule, not a fixed 16 bytes: a build without SIMD (Debian armhf) needs none,
    // and its fftwf_malloc gives what malloc gives (8 bytes there).
    EXPECT_EQ(fftwf_alignment_of(b.data()), 0);
    for (std::size_t i = 0; i < b.size(); ++i)
        ASSERT_EQ(b[i], 0.0f);
}
