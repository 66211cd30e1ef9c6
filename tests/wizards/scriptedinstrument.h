#pragma once
// An Instrument for the wizards' tests without a server: the Probe reports the devices asked
// for, every move is done at once, and each Collect gives spectra with one echo whose level
// follows `levelDb(request)`; `hold` keeps the next request Pending until release().

#include "instrument.h"

#include "derivedparams.h"
#include "radarconfig.h"

#include <cmath>
#include <functional>

namespace radar::test {

class ScriptedInstrument : public characterization::Instrument {
public:
    using Request = characterization::Request;
    using Reply = characterization::Reply;

    characterization::InstrumentInfo info;
    double echoM = 4.0;
    // Level of the echo for the pose the last move set (Gaussian beam of 26 deg by default).
    std::function<double(double panDeg, double tiltDeg)> levelDb = [](double pan, double tilt) {
        const double w = 26.0;
        return -20.0 - 10 * std::log10(2.0) * (std::pow(pan / (w / 2), 2) + std::pow(tilt / (w / 2), 2));
    };
    bool hold = false;
    int holdAtBegin = -1;   // hold from this request on (1 = the Probe)
    int begun = 0;
    int cancelled = 0;
    Request last;

    ScriptedInstrument()
    {
        info.idn = "Scripted,Lambda-SIM,0,test";
        info.hasPanTilt = true;
        info.isSimulator = true;
        info.configJson = "{}";
    }

    void begin(const Request &r) override
    {
        ++begun;
        if (begun == holdAtBegin)
            hold = true;
        last = r;
        if (r.kind == Request::Kind::MovePanTilt) {
            m_pan = r.panDeg;
            m_tilt = r.tiltDeg;
        }
        m_pending = true;
    }

    Reply::Status poll(Reply &reply) override
    {
        if (!m_pending || hold)
            return Reply::Status::Pending;
        m_pending = false;
        reply = {};
        reply.status = Reply::Status::Done;
        if (last.kind == Request::Kind::Probe)
            reply.info = info;
        if (last.kind == Request::Kind::Collect)
            for (int i = 0; i < last.count; ++i)
                reply.frames.push_back(frame());
        return reply.status;
    }

    void cancel() override
    {
        ++cancelled;
        m_pending = false;
    }

    void release() { hold = false; }

private:
    Frame frame()
    {
        const DerivedParams d = derive(info.config);
        Frame f;
        f.seq = ++m_seq;
        f.kind = FrameKind::Spectrum;
        f.panDeg = static_cast<float>(m_pan);
        f.tiltDeg = static_cast<float>(m_tilt);
        f.spectrumDb.assign(static_cast<std::size_t>(d.binCount), -90.0f);
        const int bin = d.binOfRange(echoM);
        f.spectrumDb[static_cast<std::size_t>(bin)] = static_cast<float>(levelDb(m_pan, m_tilt));
        return f;
    }

    bool m_pending = false;
    double m_pan = 0, m_tilt = 0;
    std::uint64_t m_seq = 0;
};

} // namespace radar::test
