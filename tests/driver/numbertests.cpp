// Numbers on the wire (issue 11): integers beyond int must not wrap into range, 64-bit seeds and
// sequence numbers keep their whole range, and parsing and printing do not follow the process's
// locale (the workbench runs its built-in server under QApplication's, e.g. Czech with ',').
#include "testserver.h"

#include "parameters.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cstdint>
#include <string>

using namespace radar;
using namespace radar::protocol;
using namespace radar::test;

namespace {

// Switches LC_ALL to Czech (decimal comma) for one test and back to "C" after it.
class CzechLocale : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (!std::setlocale(LC_ALL, "cs_CZ.UTF-8"))
            GTEST_SKIP() << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    }
    void TearDown() override { std::setlocale(LC_ALL, "C"); }
};

Parameter token(const std::string &text)
{
    return {Parameter::Type::Token, text};
}

std::string lastError(client::SyncClient &c)
{
    return q(c, "SYST:ERR?");
}

} // namespace

TEST_F(CzechLocale, DecimalsParseWithAPointWhateverTheLocale)
{
    ASSERT_EQ(std::string(std::localeconv()->decimal_point), ",") << "the locale under test uses a decimal comma";
    auto v = parseDecimal("12.5");
    ASSERT_TRUE(v.has_value());
    EXPECT_DOUBLE_EQ(*v, 12.5);
    EXPECT_DOUBLE_EQ(*parseDecimal("-3.E-2"), -0.03);
    EXPECT_DOUBLE_EQ(*parseDecimal("+.5"), 0.5);
    EXPECT_FALSE(parseDecimal("12,5").has_value()) << "a comma separates parameters; it is never a decimal point";
}

TEST_F(CzechLocale, NumbersPrintWithAPointWhateverTheLocale)
{
    EXPECT_EQ(formatNumber(3.5), "3.5");
    EXPECT_EQ(formatNumber(-0.03), "-0.03");
    EXPECT_EQ(formatNumber(1.5e-7), "1.5e-07");
    EXPECT_EQ(formatNumber(250e6), "250000000");
}

TEST_F(CzechLocale, ServerReadsAndAnswersDecimalsWithAPoint)
{
    TestServer s;
    auto c = s.connect();
    cmd(c, "CONF:DET:THR -40.5");
    EXPECT_EQ(q(c, "CONF:DET:THR?"), "-40.5");
    cmd(c, "PTU:PAN 12.5");
    EXPECT_EQ(q(c, "PTU:PAN?"), "12.5");
}

TEST(Parameters, UnderflowReadsAsZeroAndOverflowIsRefused)
{
    EXPECT_EQ(*parseDecimal("1e-400"), 0.0);
    EXPECT_FALSE(parseDecimal("1e400").has_value());
    EXPECT_FALSE(parseDecimal("-1e400").has_value());
}

TEST(Parameters, Unsigned64KeepsItsWholeRangeExactly)
{
    std::uint64_t v = 7;
    EXPECT_FALSE(readUnsigned64(token("18446744073709551615"), "SIM:SEED", v).failed());
    EXPECT_EQ(v, UINT64_MAX);
    EXPECT_FALSE(readUnsigned64(token("9007199254740993"), "SIM:SEED", v).failed());
    EXPECT_EQ(v, 9007199254740993u) << "no rounding through a double";
    EXPECT_FALSE(readUnsigned64(token("+00042"), "SIM:SEED", v).failed());
    EXPECT_EQ(v, 42u);
    EXPECT_FALSE(readUnsigned64(token("1.5e3"), "SIM:SEED", v).failed());
    EXPECT_EQ(v, 1500u);
    v = 7;
    for (const char *bad : {"18446744073709551616", "99999999999999999999999", "1.8446744073709552e19", "-1", "2.5"}) {
        ScpiError e = readUnsigned64(token(bad), "SIM:SEED", v);
        EXPECT_EQ(e.code, -222) << bad;
        EXPECT_NE(e.detail.find("SIM:SEED"), std::string::npos) << e.detail;
        EXPECT_NE(e.detail.find("0 to 18446744073709551615"), std::string::npos) << e.detail;
    }
    EXPECT_EQ(readUnsigned64(token("abc"), "SIM:SEED", v).code, -104);
    EXPECT_EQ(v, 7u) << "a refused value changes nothing";
}

TEST(Parameters, IntegerBeyondLongLongIsOutOfRangeNotUndefined)
{
    NumericLimits wide{-1e30, 1e30, 0};
    long long v = 5;
    ScpiError e = readInteger(token("1e20"), "N", wide, v);
    EXPECT_EQ(e.code, -222);
    EXPECT_EQ(v, 5);
}

TEST(ServerIntegers, BeyondIntIsRefusedNotWrapped)
{
    TestServer s;
    auto c = s.connect();
    std::string before = q(c, "CONF:ALL?");
    // 4294967584 = 2^32 + 288: cast to int it was 288, a valid sample count.
    EXPECT_EQ(cmdCode(c, "CONF:ADC:SAMP 4294967584"), -222);
    for (const char *line : {"CONF:ADC:SAMP 4294967584", "CONF:ADC:DIV 4294967300", "CONF:DDS:SLOP 4294967424", "CONF:DDS:NINC -4294966784",
                             "CONF:PROC:PAD 4294967297", "CONF:DDS:FST 4298899456", "CONF:ADC:SAMP 2147483936"}) {
        std::string error;
        EXPECT_FALSE(c.command(line, error)) << line;
        EXPECT_EQ(errorCode(error), -222) << line << ": " << error;
        std::string header = std::string(line).substr(0, std::string(line).find(' '));
        EXPECT_NE(error.find(header), std::string::npos) << "names the field: " << error;
        EXPECT_NE(error.find(" to "), std::string::npos) << "names the allowed range: " << error;
    }
    EXPECT_EQ(q(c, "CONF:ALL?"), before) << "state unchanged, config_id included";
    EXPECT_EQ(q(c, "CONF:ADC:SAMP?"), "288");
}

TEST(ServerIntegers, AfterSeqTakesTheWholeUint64Range)
{
    TestServer s;
    auto c = s.connect();
    // Beyond uint64: refused at once with the allowed range.
    std::string answer, error;
    EXPECT_FALSE(c.query("FETC:IF? 18446744073709551616", answer, error));
    EXPECT_EQ(errorCode(error), -222) << error;
    EXPECT_NE(error.find("after_seq"), std::string::npos) << error;
    EXPECT_NE(error.find("18446744073709551615"), std::string::npos) << error;
    // In range (20 digits): accepted, and then no frame is that new: -230 after the wait.
    EXPECT_EQ(queryCode(c, "FETC:IF? 18446744073709551614"), -230);
}

TEST(ServerIntegers, SimSeedTakesTheWholeUint64Range)
{
    server::ServerOptions o = fakeOptions();
    o.backend = "sim";
    TestServer s(o);
    auto c = s.connect();
    EXPECT_EQ(cmdCode(c, "SIM:SEED 18446744073709551615"), 0);
    std::string error;
    EXPECT_FALSE(c.command("SIM:SEED 18446744073709551616", error));
    EXPECT_EQ(errorCode(error), -222) << error;
    EXPECT_NE(error.find("SIM:SEED"), std::string::npos) << error;
    EXPECT_NE(error.find("0 to 18446744073709551615"), std::string::npos) << error;
    EXPECT_EQ(lastError(c), "0,\"No error\"");
}
