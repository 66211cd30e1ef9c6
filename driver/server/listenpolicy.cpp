#include "listenpolicy.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>

namespace radar::server {

namespace {

bool isLoopback(const sockaddr *sa)
{
    if (sa->sa_family == AF_INET) {
        const auto *in = reinterpret_cast<const sockaddr_in *>(sa);
        return (ntohl(in->sin_addr.s_addr) >> 24) == 127;
    }
    if (sa->sa_family == AF_INET6) {
        const auto *in6 = reinterpret_cast<const sockaddr_in6 *>(sa);
        if (IN6_IS_ADDR_LOOPBACK(&in6->sin6_addr))
            return true;
        return IN6_IS_ADDR_V4MAPPED(&in6->sin6_addr) && in6->sin6_addr.s6_addr[12] == 127;
    }
    return false;
}

} // namespace

bool isLoopbackHost(const std::string &host)
{
    // The empty host and the wildcard addresses (0.0.0.0, ::) listen on every interface.
    if (host.empty())
        return false;
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo *res = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res)
        return false;
    bool all = true;
    for (const addrinfo *ai = res; ai; ai = ai->ai_next)
        all = all && isLoopback(ai->ai_addr);
    freeaddrinfo(res);
    return all;
}

std::string openListenRefusal(const std::string &host, unsigned port, const std::string &tokenFile)
{
    if (!tokenFile.empty() || isLoopbackHost(host))
        return {};
    const std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
    return "refusing to listen on " + shown + ":" + std::to_string(port) +
           " without a token (--require-token-off-loopback): give --token-file FILE, or listen on a loopback"
           " address such as 127.0.0.1:" + std::to_string(port);
}

} // namespace radar::server
