#include "radarserver.h"

#include "servercore.h"

namespace radar::server {

RadarServer::RadarServer(ServerOptions options) : m_options(std::move(options)) {}

RadarServer::~RadarServer()
{
    stop();
}

bool RadarServer::start(std::string &error)
{
    if (m_core) {
        error = "the server is already running";
        return false;
    }
    auto core = std::make_unique<ServerCore>(m_options);
    if (!core->start(error)) {
        core->stop();
        return false;
    }
    m_core = std::move(core);
    return true;
}

uint16_t RadarServer::port() const
{
    return m_core ? m_core->port() : 0;
}

std::string RadarServer::host() const
{
    return m_core ? m_core->host() : m_options.host;
}

void RadarServer::stop()
{
    if (m_core) {
        m_core->stop();
        m_core.reset();
    }
}

bool RadarServer::running() const
{
    return m_core && m_core->running();
}

ServerStats RadarServer::stats() const
{
    return m_core ? m_core->stats() : ServerStats{};
}

} // namespace radar::server
