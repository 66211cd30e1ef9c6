#pragma once
// SCPI mnemonic matching, shared by the configuration's enum names and the server's parser.

#include <string_view>

namespace radar {

// True when `word` is the short form (the mnemonic's capitals, plus any trailing digits) or the
// long form of `mnemonic`, case-insensitively. "TRI" and "triangle" match "TRIangle".
bool matchesMnemonic(std::string_view word, std::string_view mnemonic);

// ASCII case-insensitive equality.
bool equalsIgnoreCase(std::string_view a, std::string_view b);

} // namespace radar
