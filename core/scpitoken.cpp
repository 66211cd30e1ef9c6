#include "scpitoken.h"

#include <cctype>
#include <string>

namespace radar {

bool equalsIgnoreCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i])))
            return false;
    }
    return true;
}

bool matchesMnemonic(std::string_view word, std::string_view mnemonic)
{
    std::string shortForm;
    for (char c : mnemonic) {
        if (std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)))
            shortForm.push_back(c);
    }
    return equalsIgnoreCase(word, shortForm) || equalsIgnoreCase(word, mnemonic);
}

} // namespace radar
