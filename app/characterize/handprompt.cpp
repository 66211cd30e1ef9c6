#include "handprompt.h"

#include "numbertext.h"

namespace radar::characterize {

bool HandPrompt::readLine(std::string &line)
{
    line.clear();
    int c = 0;
    while ((c = std::fgetc(m_in)) != EOF && c != '\n')
        line += static_cast<char>(c);
    if (c == EOF && line.empty())
        return false;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
        line.pop_back();
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
        line.erase(0, 1);
    return true;
}

HandPrompt::Outcome HandPrompt::ask(const std::string &instruction, const std::string &valuePrompt,
                                    std::optional<double> &value)
{
    value.reset();
    std::fprintf(m_out, "\n>>> %s\n", instruction.c_str());
    for (;;) {
        if (valuePrompt.empty())
            std::fputs("    Press Enter when done.\n", m_out);
        else
            std::fprintf(m_out, "    Type %s and press Enter (or just Enter to keep the planned value).\n",
                         valuePrompt.c_str());
        std::fflush(m_out);
        std::string line;
        if (!readLine(line))
            return Outcome::EndOfInput;
        if (valuePrompt.empty() || line.empty())
            return Outcome::Done;
        double v = 0;
        if (parseNumber(line, v)) {
            value = v;
            return Outcome::Done;
        }
        std::fprintf(m_out, "    '%s' is not a number (use a '.' for decimals, e.g. 1.25).\n", line.c_str());
    }
}

} // namespace radar::characterize
