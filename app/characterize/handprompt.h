#pragma once
// A hand step on a terminal: the instruction on stderr, then wait for Enter on stdin. When the
// step may be answered with a number (range: the true distance), a typed number is returned;
// an empty line keeps the planned value. End of input means nobody is there to do the step.

#include <cstdio>
#include <optional>
#include <string>

namespace radar::characterize {

class HandPrompt {
public:
    HandPrompt(std::FILE *in, std::FILE *out) : m_in(in), m_out(out) {}
    enum class Outcome { Done, EndOfInput };
    Outcome ask(const std::string &instruction, const std::string &valuePrompt, std::optional<double> &value);

private:
    bool readLine(std::string &line);
    std::FILE *m_in;
    std::FILE *m_out;
};

} // namespace radar::characterize
