#include "answerkind.h"

#include <array>
#include <cctype>

namespace radar::wire {
namespace {

// A SCPI mnemonic: its short form (the capitals) or its long form, case-insensitive.
bool matchesMnemonic(std::string_view word, std::string_view longForm)
{
    std::size_t shortLength = 0;
    while (shortLength < longForm.size() && std::isupper(static_cast<unsigned char>(longForm[shortLength])))
        ++shortLength;
    if (word.size() != shortLength && word.size() != longForm.size())
        return false;
    for (std::size_t i = 0; i < word.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(word[i])) != std::tolower(static_cast<unsigned char>(longForm[i])))
            return false;
    }
    return true;
}

bool matchesAny(std::string_view word, std::initializer_list<std::string_view> forms)
{
    for (auto f : forms) {
        if (matchesMnemonic(word, f))
            return true;
    }
    return false;
}

} // namespace

AnswerKind answerKindOf(std::string_view line)
{
    std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos)
        return AnswerKind::Text;
    std::string_view header = line.substr(start);
    header = header.substr(0, header.find_first_of(" \t;"));
    if (!header.empty() && header.front() == ':')
        header.remove_prefix(1);
    if (header.empty() || header.back() != '?')
        return AnswerKind::Text;
    header.remove_suffix(1);
    const auto colon = header.find(':');
    if (colon == std::string_view::npos)
        return AnswerKind::Text;
    const std::string_view root = header.substr(0, colon), leaf = header.substr(colon + 1);
    // MEASure:IF?, MEASure:SPECtrum?, FETCh:IF?, FETCh:SPECtrum? answer frames (protocol.md).
    if (matchesAny(root, {"MEASure", "FETCh"}) && matchesAny(leaf, {"IF", "SPECtrum"}))
        return AnswerKind::Block;
    return AnswerKind::Text;
}

} // namespace radar::wire
