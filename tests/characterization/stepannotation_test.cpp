// The step annotations read back: parameters round trip, other annotations are skipped, and a
// damaged or foreign one is an error naming what is wrong.

#include "stepannotation.h"

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::characterization;

namespace {

bool rebuild(const std::vector<std::string> &texts, AnyRun &run, std::string &error)
{
    return rebuildRun(texts, RunContext{"idn", "{}", RadarConfig{}},
                      [](std::uint64_t seq, Frame &f) {
                          f.seq = seq;
                          f.kind = FrameKind::Spectrum;
                          return seq < 100;
                      },
                      run, error);
}

} // namespace

TEST(StepAnnotation, RangeParametersAndStepsRoundTrip)
{
    RangeParams p;
    p.targetDistanceM = 6.25;
    p.trueRange = {0.5, 6.0, 0.01};
    p.perStep = 3;
    p.detector = DetectorMode::Cfar;
    RangeRun::Step step;
    step.trueM = 0.1 + 0.2; // not a short decimal: must read back bit for bit
    for (std::uint64_t s : {7u, 8u, 9u}) {
        Frame f;
        f.seq = s;
        step.frames.push_back(f);
    }
    AnyRun run;
    std::string error;
    ASSERT_TRUE(rebuild({"a note, not JSON", runAnnotation(p), "{\"other\":1}", stepAnnotation(0, step)}, run, error)) << error;
    const RangeRun &r = std::get<RangeRun>(run);
    EXPECT_EQ(r.params.targetDistanceM, 6.25);
    EXPECT_EQ(r.params.trueRange.step, 0.01);
    EXPECT_EQ(r.params.perStep, 3);
    EXPECT_EQ(r.params.detector, DetectorMode::Cfar);
    ASSERT_EQ(r.steps.size(), 1u);
    EXPECT_EQ(r.steps[0].trueM, 0.1 + 0.2);
    ASSERT_EQ(r.steps[0].frames.size(), 3u);
    EXPECT_EQ(r.steps[0].frames[2].seq, 9u);
    EXPECT_EQ(r.context.idn, "idn");
}

TEST(StepAnnotation, ErrorsNameWhatIsWrong)
{
    AnyRun run;
    std::string error;
    EXPECT_FALSE(rebuild({}, run, error));
    EXPECT_NE(error.find("no characterization run"), std::string::npos) << error;
    EXPECT_FALSE(rebuild({R"({"characterize":"beam","step":0,"pan_deg":0,"tilt_deg":0,"seqs":[1]})"}, run, error));
    EXPECT_NE(error.find("before the run's parameters"), std::string::npos) << error;
    EXPECT_FALSE(rebuild({R"({"characterize":"beam","format":1,"params":{"pan":[1,2],"tilt":[0,0,1],"per_node":1}})"}, run, error));
    EXPECT_NE(error.find("\"pan\""), std::string::npos) << error;
    EXPECT_FALSE(rebuild({R"({"characterize":"sonar","format":1,"params":{}})"}, run, error));
    EXPECT_NE(error.find("unknown procedure \"sonar\""), std::string::npos) << error;
    const std::string params = R"({"characterize":"visibility","format":1,"params":{"material":"brick","angles":[-1,1,1],"distance_m":2,"per_angle":1}})";
    EXPECT_FALSE(rebuild({params, R"({"characterize":"visibility","step":0,"angle_deg":0,"seqs":[100]})"}, run, error));
    EXPECT_NE(error.find("frame seq 100 is not in the recording"), std::string::npos) << error;
    EXPECT_FALSE(rebuild({params, R"({"characterize":"visibility","step":0,"angle_deg":"x","seqs":[1]})"}, run, error));
    EXPECT_NE(error.find("\"angle_deg\" has the wrong type"), std::string::npos) << error;
    EXPECT_NE(error.find("annotation 2"), std::string::npos) << error;
}
