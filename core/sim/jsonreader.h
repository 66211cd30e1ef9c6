#pragma once
// Path-aware reading of scene JSON: every failure throws SceneError whose message starts with
// the JSON path at fault (`walls[3].height`) and says what is allowed. Internal to the parser.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace radar::sim {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace json {

std::string member(const std::string &path, const std::string &key);   // "a.b" or "b"
std::string element(const std::string &path, std::size_t index);       // "a[3]"
std::string describe(const nlohmann::json &value);                     // short text of a value

[[noreturn]] void fail(const std::string &path, const std::string &what);

// The object at `path` must hold only the listed keys (catches typos like "refelctors").
void requireObject(const nlohmann::json &value, const std::string &path);
void checkKeys(const nlohmann::json &object, const std::string &path, std::initializer_list<const char *> allowed);

// A number in [lo, hi] (open ends when the flags say so).
struct Range {
    double lo = -1e300, hi = 1e300;
    bool loOpen = false, hiOpen = false;
};
double number(const nlohmann::json &value, const std::string &path, Range range);
std::uint64_t unsignedInteger(const nlohmann::json &value, const std::string &path);
std::string string(const nlohmann::json &value, const std::string &path);
bool boolean(const nlohmann::json &value, const std::string &path);
const nlohmann::json &array(const nlohmann::json &value, const std::string &path, std::size_t minSize,
                            std::size_t maxSize = static_cast<std::size_t>(-1));
std::array<double, 2> point2(const nlohmann::json &value, const std::string &path);
std::array<double, 3> point3(const nlohmann::json &value, const std::string &path);

} // namespace json
} // namespace radar::sim
