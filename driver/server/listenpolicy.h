#pragma once
// --require-token-off-loopback (the service uses it): a server that other machines can reach
// must ask for a token. Without the option, any --listen address is allowed (protocol.md).

#include <string>

namespace radar::server {

// True when every address HOST resolves to is a loopback one (127.0.0.0/8, ::1, ::ffff:127.x).
bool isLoopbackHost(const std::string &host);

// Empty when a server on host:port may start; else the one-line reason it must not: an address
// other than loopback without a token file.
std::string openListenRefusal(const std::string &host, unsigned port, const std::string &tokenFile);

} // namespace radar::server
