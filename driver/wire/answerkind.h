#pragma once
// What a query answers, from its header (protocol.md): the frame queries answer a
// definite-length block, everything else one text line. A client must know this before it
// reads, or a text answer that happens to begin with '#' is taken for a block.

#include <string_view>

namespace radar::wire {

enum class AnswerKind {
    Text,  // one line; a leading '#' is part of the text
    Block, // a block #<d><len><bytes>, or a text line when the query failed (the error's line)
};

// The kind of the first query of `line` (for example "FETC:IF? 12;:SYST:ERR?" -> Block).
// Header forms are case-insensitive, short or long, with or without a leading ':'.
AnswerKind answerKindOf(std::string_view line);

} // namespace radar::wire
