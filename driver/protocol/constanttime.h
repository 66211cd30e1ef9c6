#pragma once
// Comparison of a secret (the server's token) with what a client sent, in a time that depends
// on the secret's length only: an early exit at the first differing byte would let a client
// find the token byte by byte by timing its answers.

#include <string_view>

namespace radar::protocol {

bool equalsConstantTime(std::string_view secret, std::string_view given);

} // namespace radar::protocol
