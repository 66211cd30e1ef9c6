#include "soakclient.h"

#include "framecodec.h"

#include <nlohmann/json.hpp>

#include <span>
#include <vector>

namespace radar::soak {

std::string scpiBlock(const std::string &text)
{
    const std::string length = std::to_string(text.size());
    std::string block = "#";
    block += std::to_string(length.size());
    block += length;
    block += text;
    return block;
}

namespace {

// The configurations the Configurer cycles through: all valid, with frames of similar size, so
// the ring's bytes (and the server's memory) do not depend on when the change came.
const std::vector<std::string> &configChanges()
{
    static const std::vector<std::string> changes = {
        "CONF:ALL " + scpiBlock(R"({"samples":576,"divider":4,"window":"BLACKMAN","padding":1})"),
        "CONF:DDS:BWID 200e6",
        "CONF:ALL " + scpiBlock(R"({"samples":288,"divider":8,"window":"HANN","padding":2,"detector_mode":"CFAR"})"),
        "CONF:DDS:BWID 250e6;:CONF:PROC:WIND HAMM",
    };
    return changes;
}

} // namespace

SoakClient::SoakClient(std::string address, ClientRole role, int index)
    : m_address(std::move(address)), m_role(role), m_index(index)
{
}

SoakClient::~SoakClient()
{
    join();
}

std::string SoakClient::name() const
{
    static const char *names[] = {"keep-up", "slow", "vanishing", "poller", "configurer"};
    return std::string(names[static_cast<int>(m_role)]) + " #" + std::to_string(m_index);
}

void SoakClient::start(Clock::time_point until)
{
    m_until = until;
    m_thread = std::thread([this] { run(); });
}

void SoakClient::join()
{
    if (m_thread.joinable())
        m_thread.join();
}

void SoakClient::run()
{
    switch (m_role) {
    case ClientRole::KeepUp: keepUp(); break;
    case ClientRole::Slow: slow(); break;
    case ClientRole::Vanishing: vanish(); break;
    case ClientRole::Poller: poll(); break;
    case ClientRole::Configurer: configure(); break;
    }
}

bool SoakClient::fail(const std::string &what)
{
    if (m_stats.failure.empty())
        m_stats.failure = name() + ": " + what;
    return false;
}

bool SoakClient::connect(client::SyncClient &c)
{
    std::string error;
    if (!c.connect(m_address, 5000, error))
        return fail("cannot connect: " + error);
    return true;
}

// One fetch answer: a frame block and its SYST:ERR? line, or only the line (-230: no frame
// within the server's 2 s).
bool SoakClient::readFetch(client::SyncClient &c, std::uint64_t &seq, bool &gotFrame)
{
    std::string response, error;
    bool isBlock = false;
    gotFrame = false;
    if (!c.readResponse(response, isBlock, error))
        return fail("lost the server: " + error);
    std::string errorLine = response;
    if (isBlock) {
        Frame frame;
        const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t *>(response.data()), response.size());
        if (!decodeFrame(bytes, frame, error))
            return fail("malformed frame: " + error);
        if (!c.readResponse(errorLine, isBlock, error) || isBlock)
            return fail("no error line after a frame: " + error);
        seq = frame.seq;
        gotFrame = true;
        ++m_stats.frames;
    }
    if (errorLine.rfind("0,", 0) == 0 && gotFrame)
        return true;
    if (errorLine.rfind("-230", 0) == 0 && !gotFrame) {
        ++m_stats.timeouts;
        return true;
    }
    return fail("fetch answered " + errorLine.substr(0, 120));
}

// Fetches with after_seq, `depth` requests in flight, as radar-record does: each request asks
// for the frame after the one before it, so a reader that keeps up gets every seq once.
bool SoakClient::fetchLoop(client::SyncClient &c, const char *header, int depth, std::chrono::milliseconds pause)
{
    Frame first;
    std::string error;
    if (!c.queryFrame(header, first, error))
        return fail(std::string("no first frame from ") + header + ": " + error);
    ++m_stats.frames;
    std::uint64_t last = first.seq;
    std::uint64_t requestAfter = last;
    int inFlight = 0;
    while (timeLeft() || inFlight > 0) { // at the deadline: read what is still in flight
        for (; timeLeft() && inFlight < depth; ++inFlight, ++requestAfter) {
            if (!c.sendLine(std::string(header) + " " + std::to_string(requestAfter) + ";:SYST:ERR?", error))
                return fail("send: " + error);
        }
        std::uint64_t seq = 0;
        bool got = false;
        if (!readFetch(c, seq, got))
            return false;
        --inFlight;
        if (got && seq > last) {
            m_stats.missed += seq - last - 1;
            last = seq;
        }
        // Fell behind the ring: ask from the oldest frame held on (answers to requests sent
        // before the gap showed repeat frames already seen; they are skipped above).
        if (requestAfter < last)
            requestAfter = last;
        if (pause.count() > 0)
            std::this_thread::sleep_for(pause);
    }
    return true;
}

bool SoakClient::keepUp()
{
    client::SyncClient c;
    return connect(c) && fetchLoop(c, "FETC:IF?", 8, std::chrono::milliseconds(0));
}

// Even-numbered slow readers keep many answers queued in the server.
bool SoakClient::slow()
{
    client::SyncClient c;
    return connect(c) && fetchLoop(c, "FETC:SPEC?", m_index % 2 == 0 ? 48 : 4, std::chrono::milliseconds(150));
}

bool SoakClient::vanish()
{
    for (int round = 0; timeLeft(); ++round) {
        client::SyncClient c;
        if (!connect(c))
            return false;
        std::string error, response;
        bool isBlock = false;
        for (int k = 0; k < 16; ++k) {
            if (!c.sendLine(k % 2 ? "FETC:SPEC?" : "FETC:IF? 0", error))
                return fail("send: " + error);
        }
        for (int k = 0; k < round % 4; ++k) {
            if (!c.readResponse(response, isBlock, error))
                return fail("lost the server: " + error);
            if (isBlock)
                ++m_stats.frames;
        }
        // Gone in the middle of a block: the server holds a partial message when the peer leaves.
        if (round % 2 == 1 && !c.sendLine("SIM:SCEN #41000{\"format\":\"radar-scene/1\",", error))
            return fail("send: " + error);
        c.close();
        ++m_stats.reconnects;
        std::this_thread::sleep_for(std::chrono::milliseconds(20 + (7 * round + 13 * m_index) % 60));
    }
    return true;
}

bool SoakClient::poll()
{
    client::SyncClient c;
    if (!connect(c))
        return false;
    while (timeLeft()) {
        std::string answer, error;
        if (!c.query("*IDN?", answer, error) || answer.find("Lambda-SIM") == std::string::npos)
            return fail("*IDN? answered \"" + answer + "\" " + error);
        if (!c.query("CONF:ALL?", answer, error) || !nlohmann::json::parse(answer, nullptr, false).is_object())
            return fail("CONF:ALL? answered \"" + answer.substr(0, 80) + "\" " + error);
        if (!c.query("MEAS:TARG?", answer, error))
            return fail("MEAS:TARG?: " + error);
        Frame frame;
        if (!c.queryFrame("FETC:SPEC?", frame, error))
            return fail("FETC:SPEC?: " + error);
        ++m_stats.frames;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return true;
}

bool SoakClient::configure()
{
    client::SyncClient c;
    if (!connect(c))
        return false;
    const auto &changes = configChanges();
    for (std::size_t i = 0; timeLeft(); ++i) {
        std::string error;
        if (!c.command(changes[i % changes.size()], error))
            return fail(changes[i % changes.size()] + ": " + error);
        ++m_stats.changes;
        for (int k = 0; k < 15 && timeLeft(); ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return true;
}

} // namespace radar::soak
