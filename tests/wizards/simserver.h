#pragma once
// An in-process lambda-radard for the wizards' tests: the sim backend at full speed on a free
// loopback port. Null (and the test failed) when it cannot start.

#include "radarserver.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace radar::test {

inline std::unique_ptr<server::RadarServer> startSimServer()
{
    server::ServerOptions o;
    o.backend = "sim";
    o.host = "127.0.0.1";
    o.port = 0;
    o.fast = true;
    o.quiet = true;
    auto srv = std::make_unique<server::RadarServer>(o);
    std::string error;
    if (srv->start(error))
        return srv;
    ADD_FAILURE() << "the simulated server did not start: " << error;
    return nullptr;
}

} // namespace radar::test
