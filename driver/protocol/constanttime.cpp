#include "constanttime.h"

namespace radar::protocol {

bool equalsConstantTime(std::string_view secret, std::string_view given)
{
    // Every byte of the secret is looked at whatever `given` holds; a shorter `given` is padded
    // with zeros (its length alone decides nothing early). volatile keeps the compiler from
    // turning the accumulation back into an early exit.
    volatile unsigned char diff = secret.size() == given.size() ? 0 : 1;
    const std::size_t n = given.size();
    for (std::size_t i = 0; i < secret.size(); ++i) {
        unsigned char g = i < n ? static_cast<unsigned char>(given[i]) : 0;
        diff = diff | (static_cast<unsigned char>(secret[i]) ^ g);
    }
    return diff == 0;
}

} // namespace radar::protocol
