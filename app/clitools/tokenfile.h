#pragma once
// The token file of --token-file (cli.md): the token is its first line, blanks around it
// dropped.

#include <string>

namespace radar::cli {

// False with "cannot read the token file PATH" when the file cannot be read or is empty.
bool readTokenFile(const std::string &path, std::string &token, std::string &error);

} // namespace radar::cli
