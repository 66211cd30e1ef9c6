#include "parametermodel.h"

#include "configjson.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::widgets;

TEST(ParameterModel, DefaultsAreValidAndDerivedMatchesTheCore)
{
    ParameterModel m;
    EXPECT_TRUE(m.valid());
    const DerivedParams d = derive(RadarConfig{});
    EXPECT_DOUBLE_EQ(m.derived().binM, d.binM);
    EXPECT_EQ(m.derived().fftLength, d.fftLength);
    EXPECT_TRUE(m.nonDefaultFields().isEmpty());
}

TEST(ParameterModel, DerivedValuesFollowEachEdit)
{
    ParameterModel m;
    QSignalSpy spy(&m, &ParameterModel::changed);
    m.edit([](RadarConfig &c) { c.dds.bandwidthHz = 125e6; });
    EXPECT_EQ(spy.count(), 1);
    RadarConfig expected;
    expected.dds.bandwidthHz = 125e6;
    EXPECT_DOUBLE_EQ(m.derived().bandwidthHz, derive(expected).bandwidthHz);
    EXPECT_DOUBLE_EQ(m.derived().binM, derive(expected).binM);
    EXPECT_EQ(m.nonDefaultFields(), QStringList{"bandwidth_hz"});
    m.edit([](RadarConfig &c) { c.dds.bandwidthHz = 125e6; }); // no change, no signal
    EXPECT_EQ(spy.count(), 1);
}

TEST(ParameterModel, AFieldErrorNamesTheFieldAndKeepsTheLastValidDerived)
{
    ParameterModel m;
    const double binBefore = m.derived().binM;
    m.edit([](RadarConfig &c) { c.adc.samples = 4096; }); // 4096 x 8 > 16384
    EXPECT_FALSE(m.valid());
    EXPECT_FALSE(m.errorFor("samples").isEmpty());
    EXPECT_TRUE(m.errorFor("padding").isEmpty());
    EXPECT_EQ(m.allMessages().split('\n').size(), static_cast<qsizetype>(validate(m.config()).size()));
    EXPECT_TRUE(m.allMessages().contains("16384"));
    EXPECT_DOUBLE_EQ(m.derived().binM, binBefore);
}

TEST(ParameterModel, PendingComparesWithTheAppliedConfiguration)
{
    ParameterModel m;
    RadarConfig applied;
    applied.processing.padding = 4;
    m.setApplied(applied);
    EXPECT_TRUE(m.pending());
    m.setConfig(applied);
    EXPECT_FALSE(m.pending());
    EXPECT_TRUE(m.differsFromDefault("padding"));
    EXPECT_FALSE(m.differsFromDefault("window"));
}
