// parseJson: every kind of hostile text is refused with one bounded sentence naming the JSON path,
// nothing throws, and nesting beyond the limit is refused before a deep value exists.
#include "jsonparse.h"

#include <gtest/gtest.h>

#include <string>

using namespace radar;
using nlohmann::json;

namespace {

std::string refuse(const std::string &text, const JsonParseOptions &options = {})
{
    json out = "untouched";
    std::string error;
    EXPECT_FALSE(parseJson(text, out, error, options)) << text.substr(0, 80);
    EXPECT_EQ(out, "untouched");
    EXPECT_FALSE(error.empty());
    EXPECT_LT(error.size(), 600u) << "messages stay short whatever the input";
    return error;
}

std::string nested(std::size_t depth, char open, char close, const std::string &inner = "")
{
    return std::string(depth, open) + inner + std::string(depth, close);
}

std::string nestedObjects(std::size_t depth)
{
    std::string text;
    for (std::size_t i = 0; i < depth; ++i)
        text += "{\"a\":";
    text += "1";
    text += std::string(depth, '}');
    return text;
}

} // namespace

TEST(JsonParse, ReadsOrdinaryJson)
{
    json out;
    std::string error;
    ASSERT_TRUE(parseJson(R"({"a": [1, 2.5, "x", true, null], "b": {"c": -3}})", out, error)) << error;
    EXPECT_EQ(out["a"][1], 2.5);
    EXPECT_EQ(out["b"]["c"], -3);
}

TEST(JsonParse, NumberOverflowIsRefusedWithItsPath)
{
    EXPECT_EQ(refuse(R"({"seed": 1e400})"), "seed: the number 1e400 at byte 14 is too large; allowed: numbers of magnitude below 1.8e308");
    const std::string error = refuse(R"({"walls": [{"height": 1}, {"height": -1e400}]})");
    EXPECT_EQ(error.rfind("walls[1].height: the number -1e400", 0), 0u) << error;
    EXPECT_NE(refuse("1e400").find("JSON: the number 1e400"), std::string::npos);
}

TEST(JsonParse, AnIntegerBeyond64BitsIsANumberNotAWrappedInteger)
{
    json out;
    std::string error;
    ASSERT_TRUE(parseJson(R"({"seed": 18446744073709551616})", out, error)) << error;
    EXPECT_TRUE(out["seed"].is_number_float()) << "2^64 cannot be an unsigned 64-bit integer";
}

TEST(JsonParse, AMegabyteOfDigitsGivesAShortMessage)
{
    const std::string digits = "1" + std::string(1 << 20, '0');
    const std::string error = refuse("{\"x\": " + digits + "}");
    EXPECT_EQ(error.rfind("x: the number 10000", 0), 0u) << error;
}

TEST(JsonParse, SyntaxErrorsNameThePathAndPosition)
{
    const std::string error = refuse(R"({"a": [1, 2, tru]})");
    EXPECT_EQ(error.rfind("a[2]: not valid JSON at line 1, column", 0), 0u) << error;
    EXPECT_NE(refuse("").find("JSON: not valid JSON"), std::string::npos);
    EXPECT_NE(refuse("{} x").find("not valid JSON"), std::string::npos);
    EXPECT_EQ(refuse("{", {.maxDepth = 64, .root = "scene"}).rfind("scene: not valid JSON", 0), 0u);
}

TEST(JsonParse, AnUnterminatedHugeStringGivesAShortMessage)
{
    const std::string error = refuse("{\"name\": \"" + std::string(4 << 20, 'a'));
    EXPECT_NE(error.find("name: not valid JSON"), std::string::npos) << error;
}

TEST(JsonParse, DeepArraysAreRefusedBeforeTheyExist)
{
    const std::string error = refuse(nested(150000, '[', ']'));
    EXPECT_NE(error.find("nested deeper than 64 levels; allowed: at most 64"), std::string::npos) << error;
    // The path of the level that was too deep, made of element indices.
    EXPECT_EQ(error.rfind("[0][0][0]", 0), 0u) << error;
}

TEST(JsonParse, DeepObjectsAreRefused)
{
    const std::string error = refuse(nestedObjects(150000));
    EXPECT_EQ(error.rfind("a.a.a.a", 0), 0u) << error;
    EXPECT_NE(error.find("nested deeper than 64"), std::string::npos) << error;
}

TEST(JsonParse, TheDepthLimitIsExact)
{
    json out;
    std::string error;
    EXPECT_TRUE(parseJson(nested(64, '[', ']'), out, error)) << error;
    EXPECT_TRUE(parseJson(nestedObjects(64), out, error)) << error;
    refuse(nested(65, '[', ']'));
    refuse(nestedObjects(65));
    EXPECT_TRUE(parseJson(nested(3, '[', ']'), out, error, {.maxDepth = 3}));
    refuse(nested(4, '[', ']'), {.maxDepth = 3});
}

TEST(JsonParse, HugeKeysAreCutInThePath)
{
    const std::string key(100000, 'k');
    const std::string error = refuse("{\"" + key + "\": [1e999]}");
    EXPECT_EQ(error.rfind("kkkk", 0), 0u) << error;
    EXPECT_NE(error.find("...[0]: the number 1e999"), std::string::npos) << error;
}

TEST(JsonDescribe, SmallValuesReadAsDump)
{
    const json v = json::parse(R"({"a":[1,2.5,"x"],"b":null})");
    EXPECT_EQ(describeJson(v, 100), v.dump());
    EXPECT_EQ(describeJson(json("it's"), 100), "\"it's\"");
    EXPECT_EQ(describeJson(json(true)), "true");
}

TEST(JsonDescribe, LongValuesAreCut)
{
    const std::string text = describeJson(json(std::string(1 << 20, 'x')), 40);
    EXPECT_EQ(text.size(), 40u);
    EXPECT_EQ(text.substr(text.size() - 3), "...");
    json wide = json::array();
    for (int i = 0; i < 100000; ++i)
        wide.push_back(i);
    EXPECT_EQ(describeJson(wide, 20), "[0,1,2,3,4,5,6,7,...");
}

TEST(JsonDescribe, DeepValuesDoNotOverflowTheStack)
{
    // nlohmann builds this without recursion (dump() would overflow the stack on it).
    const json deep = json::parse(nested(150000, '[', ']'));
    EXPECT_EQ(describeJson(deep, 10), "[[[[[[[...");
}

TEST(JsonDescribe, InvalidUtf8DoesNotThrow)
{
    EXPECT_NO_THROW(describeJson(json(std::string("\xff\xfe abc"))));
    EXPECT_EQ(shortText("abc", 40), "abc");
    EXPECT_EQ(shortText(std::string(50, 'a'), 10), "aaaaaaa...");
    // A cut never splits a UTF-8 sequence.
    EXPECT_EQ(shortText("\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9", 6), "\xc3\xa9...");
}
