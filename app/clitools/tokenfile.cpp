#include "tokenfile.h"

#include <fstream>

namespace radar::cli {

bool readTokenFile(const std::string &path, std::string &token, std::string &error)
{
    std::ifstream in(path);
    if (!in || !std::getline(in, token)) {
        error = "cannot read the token file " + path;
        return false;
    }
    const auto first = token.find_first_not_of(" \t\r");
    const auto last = token.find_last_not_of(" \t\r");
    token = first == std::string::npos ? "" : token.substr(first, last - first + 1);
    return true;
}

} // namespace radar::cli
