#pragma once
// SCPI program message parser (IEEE 488.2 syntax as protocol.md uses it): program message
// units joined by ';', headers of ':'-separated mnemonics (a leading ':' anchors at the root),
// common commands '*XXX', queries ending in '?', parameters separated by ',' as character or
// numeric tokens, quoted strings ("..." or '...', the quote doubled inside) and definite-length
// blocks #<d><len><bytes>. Each unit parses on its own, so one bad unit does not hide the rest.

#include "scpierror.h"

#include <string>
#include <string_view>
#include <vector>

namespace radar::protocol {

struct Parameter {
    enum class Type { Token, String, Block };
    Type type = Type::Token;
    std::string text; // the token as written, the string unquoted, or the block's bytes
};

struct ProgramUnit {
    bool common = false;        // *IDN?, *RST, ...
    bool rooted = false;        // the header started with ':'
    bool query = false;
    std::vector<std::string> nodes; // mnemonics as written ("CONF", "dds", "bwid"); common: "IDN"
    std::vector<Parameter> params;
    std::string header;         // the header as written, for messages
    ScpiError error;            // syntax problems of this unit (code != 0: do not execute)
};

// Splits `message` (one line, without LF) into its units and parses each.
std::vector<ProgramUnit> parseMessage(std::string_view message);

// Parses one unit (text between ';').
ProgramUnit parseUnit(std::string_view unit);

// Splits at ';' outside strings and blocks.
std::vector<std::string_view> splitUnits(std::string_view message);

} // namespace radar::protocol
