// Numbers as text in the C locale: formatText matches printf in the C locale, and neither it nor
// parseNumber changes when the process runs under a Czech locale (decimal comma).
#include "numbertext.h"

#include "localeguard.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <limits>

using namespace radar;

namespace {

template <typename... Args>
std::string cPrintf(const char *format, Args... args)
{
    char text[512];
    std::snprintf(text, sizeof text, format, args...);
    return text;
}

} // namespace

TEST(NumberText, MatchesPrintfInTheCLocale)
{
    const double values[] = {0.0, -0.0, 1.0, 3.5, -12.25, 0.1, 1e-7, 123456789.0, 1e21, 6103.515625,
                             std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    const char *formats[] = {"%g", "%.6g", "%.12g", "%.1f", "%.0f", "%f", "%e", "%.3E", "%10.2f", "%-10.2f|", "%+g", "%08.3f", "%G"};
    for (const char *format : formats)
        for (double v : values)
            EXPECT_EQ(formatText(format, v), cPrintf(format, v)) << format << " " << v;
    EXPECT_EQ(formatText("%.*f", 3, 2.0 / 3.0), cPrintf("%.*f", 3, 2.0 / 3.0));
    EXPECT_EQ(formatText("%d %ld %lld %zu %u %x %X %o %5d|%-5d|%05d %+d", -3, -4L, 5LL, std::size_t{6}, 7u, 255, 255, 8, 42, 42, 42, 1),
              cPrintf("%d %ld %lld %zu %u %x %X %o %5d|%-5d|%05d %+d", -3, -4L, 5LL, std::size_t{6}, 7u, 255, 255, 8, 42, 42, 42, 1));
    EXPECT_EQ(formatText("%s=%.2s %c 100%%", "key", "value", 'x'), "key=va x 100%");
    EXPECT_EQ(formatText("%s", std::string("text")), "text");
    EXPECT_EQ(formatText("%04d-%02d", 7, 3), "0007-03");
}

TEST(NumberText, MissingArgumentsAndBadConversionsDoNotCrash)
{
    EXPECT_EQ(formatText("a %d b %s c"), "a  b  c");
    EXPECT_EQ(formatText("%y %d", 5), " 5");
    EXPECT_EQ(formatText("trailing %"), "trailing ");
}

TEST(NumberText, ShortestTextReadsBack)
{
    for (double v : {0.1, 1.0 / 3.0, 6103.515625, 24.0e9, -1e-300}) {
        double back = 0;
        ASSERT_TRUE(parseNumber(shortestText(v), back)) << shortestText(v);
        EXPECT_EQ(back, v);
    }
    EXPECT_EQ(shortestText(0.1), "0.1");
}

TEST(NumberText, ParseNumberTakesTheWholeTextOnly)
{
    double v = -1;
    EXPECT_TRUE(parseNumber("12.5", v));
    EXPECT_EQ(v, 12.5);
    EXPECT_TRUE(parseNumber("+1e-4", v));
    EXPECT_EQ(v, 1e-4);
    EXPECT_TRUE(parseNumber("-3", v));
    EXPECT_EQ(v, -3);
    v = 7;
    for (const char *bad : {"", "12,5", " 1", "1 ", "1x", "nan", "inf", "1e400", "++1", "+-1", "0x10", "."})
        EXPECT_FALSE(parseNumber(bad, v)) << bad;
    EXPECT_EQ(v, 7) << "a refused text changes nothing";
}

TEST(NumberText, ParseIntegerRefusesWhatDoesNotFit)
{
    int i = 5;
    EXPECT_TRUE(parseInteger("288", i));
    EXPECT_EQ(i, 288);
    EXPECT_TRUE(parseInteger("-7", i));
    EXPECT_EQ(i, -7);
    i = 5;
    for (const char *bad : {"4294967584", "2147483648", "1e3", "12.0", "", " 1", "+-1", "x"})
        EXPECT_FALSE(parseInteger(bad, i)) << bad;
    EXPECT_EQ(i, 5);
    unsigned long long u = 0;
    EXPECT_TRUE(parseInteger("18446744073709551615", u));
    EXPECT_FALSE(parseInteger("18446744073709551616", u));
    EXPECT_FALSE(parseInteger("-1", u)) << "no wrap of negative numbers into unsigned ones";
}

TEST(NumberText, CzechLocaleChangesNothing)
{
    test::CzechLocale czech;
    ASSERT_TRUE(czech.active()) << "cs_CZ.UTF-8 is not installed (scripts/install-deps.sh generates it)";
    ASSERT_EQ(cPrintf("%.1f", 3.5), "3,5") << "the locale must really use a decimal comma for this test to mean anything";
    EXPECT_EQ(formatText("%.1f %g %.3e", 3.5, 12.5, 1500.0), "3.5 12.5 1.500e+03");
    EXPECT_EQ(numberText(0.25), "0.25");
    EXPECT_EQ(fixedText(24.0001, 3), "24.000");
    double v = 0;
    EXPECT_TRUE(parseNumber("12.5", v));
    EXPECT_EQ(v, 12.5);
    EXPECT_FALSE(parseNumber("12,5", v));
}
