#pragma once
// A small blocking client of the radar server for command-line tools and scripts (no Qt).
// Every command and query is followed by `:SYSTem:ERRor?` on the same line, so a failure is
// reported as the server's SCPI error instead of a silent timeout.

#include "answerkind.h"
#include "answerreader.h"
#include "frame.h"

#include <cstdint>
#include <string>
#include <vector>

namespace radar::client {

class SyncClient {
public:
    SyncClient() = default;
    ~SyncClient();
    SyncClient(const SyncClient &) = delete;
    SyncClient &operator=(const SyncClient &) = delete;
    SyncClient(SyncClient &&other) noexcept;
    SyncClient &operator=(SyncClient &&other) noexcept;

    // hostPort is "HOST:PORT". timeoutMs bounds the connection and each later answer
    // (a fetch may wait 2 s on the server: answers get at least 5 s).
    bool connect(const std::string &hostPort, int timeoutMs, std::string &error);
    // Sends a command; false with the server's `<code>,"<message>"` when it failed.
    bool command(const std::string &line, std::string &error);
    // One query (a header ending in '?'): the answer line without LF, or a block's bytes.
    bool query(const std::string &line, std::string &answer, std::string &error);
    // A query answering a frame block (MEAS:IF?, FETC:SPEC? 12, ...), decoded with decodeFrame.
    bool queryFrame(const std::string &line, radar::Frame &frame, std::string &error);
    void close();
    bool isConnected() const { return m_fd >= 0; }
    // How long one answer may take; a motion wait (*OPC?) may need longer than the default.
    int timeoutMs() const { return m_timeoutMs; }
    void setTimeoutMs(int timeoutMs) { m_timeoutMs = timeoutMs > 0 ? timeoutMs : m_timeoutMs; }

    // Low level, for pipelining: send a raw line (LF added) and read one response (a text line
    // without LF, or a block's bytes with isBlock set). `kind` is what the query answers: with
    // Block a leading '#' starts a block, with Text it is part of the line. A malformed answer
    // fails with the reason and closes the connection, whose stream is then out of step.
    bool sendLine(const std::string &line, std::string &error);
    bool readResponse(std::string &response, bool &isBlock, std::string &error,
                      wire::AnswerKind kind = wire::AnswerKind::Block);

private:
    bool fill(std::string &error);
    bool finishWithError(std::string &error);

    int m_fd = -1;
    int m_timeoutMs = 5000;
    wire::AnswerReader m_reader;
};

// "HOST:PORT" -> host and port; false and a sentence when malformed.
bool splitHostPort(const std::string &hostPort, std::string &host, std::uint16_t &port, std::string &error);

} // namespace radar::client
