#include "jsonreader.h"

#include "jsonparse.h"
#include "numbertext.h"

#include <cmath>

namespace radar::sim::json {
namespace {

// Scene coordinates beyond a few kilometres are certainly a mistake (and would overflow the
// range model's float maths); say so rather than simulate nonsense.
constexpr double kMaxCoordinateM = 10000.0;

std::string formatNumber(double v)
{
    return numberText(v); // %g in the C locale: messages read the same under any locale
}

std::string rangeText(const Range &r)
{
    const bool hasLo = r.lo > -1e299, hasHi = r.hi < 1e299;
    if (hasLo && hasHi)
        return std::string("a number in ") + (r.loOpen ? "(" : "[") + formatNumber(r.lo) + ", " + formatNumber(r.hi) +
               (r.hiOpen ? ")" : "]");
    if (hasLo)
        return std::string("a number ") + (r.loOpen ? "> " : ">= ") + formatNumber(r.lo);
    if (hasHi)
        return std::string("a number ") + (r.hiOpen ? "< " : "<= ") + formatNumber(r.hi);
    return "a number";
}

std::string typeName(const nlohmann::json &v)
{
    return std::string(v.type_name());
}

} // namespace

std::string member(const std::string &path, const std::string &key)
{
    return path.empty() ? key : path + "." + key;
}

std::string element(const std::string &path, std::size_t index)
{
    return path + "[" + std::to_string(index) + "]";
}

std::string describe(const nlohmann::json &value)
{
    return describeJson(value, 40); // never dump(): the value may be huge or deep
}

void fail(const std::string &path, const std::string &what)
{
    throw SceneError((path.empty() ? std::string("scene") : path) + ": " + what);
}

void requireObject(const nlohmann::json &value, const std::string &path)
{
    if (!value.is_object())
        fail(path, "expected an object, got " + typeName(value) + " " + describe(value));
}

void checkKeys(const nlohmann::json &object, const std::string &path, std::initializer_list<const char *> allowed)
{
    requireObject(object, path);
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool known = false;
        for (const char *key : allowed)
            known = known || it.key() == key;
        if (known)
            continue;
        std::string list;
        for (const char *key : allowed)
            list += (list.empty() ? "" : ", ") + std::string(key);
        fail(member(path, shortText(it.key())), "unknown field; allowed here: " + list);
    }
}

double number(const nlohmann::json &value, const std::string &path, Range r)
{
    if (!value.is_number())
        fail(path, "expected " + rangeText(r) + ", got " + typeName(value) + " " + describe(value));
    const double v = value.get<double>();
    const bool low = r.loOpen ? !(v > r.lo) : !(v >= r.lo);
    const bool high = r.hiOpen ? !(v < r.hi) : !(v <= r.hi);
    if (!std::isfinite(v) || low || high)
        fail(path, formatNumber(v) + " is out of range; allowed: " + rangeText(r));
    return v;
}

std::uint64_t unsignedInteger(const nlohmann::json &value, const std::string &path)
{
    if (!value.is_number_integer() || (value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0))
        fail(path, "expected a non-negative integer, got " + typeName(value) + " " + describe(value));
    return value.get<std::uint64_t>();
}

std::string string(const nlohmann::json &value, const std::string &path)
{
    if (!value.is_string())
        fail(path, "expected a string, got " + typeName(value) + " " + describe(value));
    return value.get<std::string>();
}

bool boolean(const nlohmann::json &value, const std::string &path)
{
    if (!value.is_boolean())
        fail(path, "expected true or false, got " + typeName(value) + " " + describe(value));
    return value.get<bool>();
}

const nlohmann::json &array(const nlohmann::json &value, const std::string &path, std::size_t minSize, std::size_t maxSize)
{
    if (!value.is_array())
        fail(path, "expected an array, got " + typeName(value) + " " + describe(value));
    if (value.size() < minSize || value.size() > maxSize) {
        const std::string allowed = minSize == maxSize ? std::to_string(minSize)
                                    : maxSize == static_cast<std::size_t>(-1) ? "at least " + std::to_string(minSize)
                                                                              : std::to_string(minSize) + " to " + std::to_string(maxSize);
        fail(path, "has " + std::to_string(value.size()) + " elements; allowed: " + allowed);
    }
    return value;
}

std::array<double, 2> point2(const nlohmann::json &value, const std::string &path)
{
    const nlohmann::json &a = array(value, path, 2, 2);
    const Range r{-kMaxCoordinateM, kMaxCoordinateM};
    return {number(a[0], element(path, 0), r), number(a[1], element(path, 1), r)};
}

std::array<double, 3> point3(const nlohmann::json &value, const std::string &path)
{
    const nlohmann::json &a = array(value, path, 3, 3);
    const Range r{-kMaxCoordinateM, kMaxCoordinateM};
    return {number(a[0], element(path, 0), r), number(a[1], element(path, 1), r), number(a[2], element(path, 2), r)};
}

} // namespace radar::sim::json
