#pragma once
// One client connection's state on the network side: input framing, the program units still
// to execute, the error queue, authentication, output queue and the wait (FETCh, MEASure,
// *OPC?, a job on the task worker) that holds back its later commands so answers stay in order.

#include "errorqueue.h"
#include "framering.h"
#include "messageframer.h"
#include "scpiparser.h"
#include "taskworker.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace radar::server {

enum class FrameData { If, Spectrum, Targets };

struct Wait {
    enum class Kind { None, Fetch, Measure, Opc, Wai, Task };
    Kind kind = Kind::None;
    FrameData data = FrameData::If;
    bool newest = false;          // FETCh without after_seq
    std::uint64_t afterSeq = 0;
    std::uint64_t ticket = 0;     // MEASure: the seq of its acquisition
    double deadlineS = 0;
    std::string header;
    std::shared_ptr<const TaskResult> task; // Task: the job's result
    std::shared_ptr<std::vector<protocol::ProgramUnit>> parsed; // Task: a message parsed off the network thread
};

struct Connection {
    int fd = -1;
    std::uint64_t id = 0;
    std::string peer;
    bool authenticated = false;
    double connectedS = 0;        // engine time of accept: the authentication deadline counts from it
    int wrongTokens = 0;          // three close the connection (protocol.md, Access)
    bool closing = false;         // close once the output is flushed (or at once when dropped)
    bool eof = false;             // the peer finished sending: answer what it sent, then close

    protocol::MessageFramer framer;
    std::string input;            // received, not yet framed
    std::size_t inputPos = 0;
    std::vector<protocol::ProgramUnit> units;
    std::size_t unitIndex = 0;
    std::vector<std::string> path; // compound-header context
    protocol::ErrorQueue errors;
    Wait wait;

    std::deque<SharedBytes> output;
    std::size_t outputOffset = 0; // bytes of output.front() already sent
    std::size_t outputBytes = 0;
    double lastProgressS = 0;     // engine time a byte of output last went out (or none waited)
    // A streaming reader (FETCh with after_seq): the last seq it was sent and when it asked.
    // Pacing to readers (--fast, simulated time) holds acquisition back for the slowest one.
    bool reader = false;
    std::uint64_t readSeq = 0;
    double lastReadS = 0;

    void send(SharedBytes bytes)
    {
        outputBytes += bytes->size();
        output.push_back(std::move(bytes));
    }
    void sendLine(std::string text)
    {
        text += '\n';
        send(std::make_shared<const std::string>(std::move(text)));
    }
};

} // namespace radar::server
