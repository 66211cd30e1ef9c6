#pragma once
// Where the session's frames go: every registered FrameSink in turn (the plots' LiveData, the
// recorder, the live map's feeder, a test's own sink). The network client and a replay feed the
// one list, so a new consumer is added without the session naming it.

#include "framesink.h"

#include <algorithm>
#include <vector>

namespace radar::workbench {

class SinkList : public widgets::FrameSink {
public:
    void add(widgets::FrameSink *sink)
    {
        if (sink && std::find(m_sinks.begin(), m_sinks.end(), sink) == m_sinks.end())
            m_sinks.push_back(sink);
    }
    void remove(widgets::FrameSink *sink) { m_sinks.erase(std::remove(m_sinks.begin(), m_sinks.end(), sink), m_sinks.end()); }
    bool contains(const widgets::FrameSink *sink) const { return std::find(m_sinks.begin(), m_sinks.end(), sink) != m_sinks.end(); }
    std::size_t size() const { return m_sinks.size(); }

    void setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived) override
    {
        for (widgets::FrameSink *s : m_sinks)
            s->setConfiguration(config, configId, derived);
    }
    void pushFrames(const std::vector<Frame> &frames) override
    {
        for (widgets::FrameSink *s : m_sinks)
            s->pushFrames(frames);
    }

private:
    std::vector<widgets::FrameSink *> m_sinks;
};

} // namespace radar::workbench
