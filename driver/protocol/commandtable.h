#pragma once
// The table of known headers: patterns in SCPI notation ("CONFigure:DDS:BWIDth",
// "SYSTem:ERRor[:NEXT]", "*IDN") with an id each, matched by short or long form. Resolution
// follows SCPI's compound-header rule: a header without a leading ':' is tried below the path
// of the previous command first, then from the root.

#include "scpiparser.h"

#include <string>
#include <string_view>
#include <vector>

namespace radar::protocol {

class CommandTable {
public:
    // `query`/`command`: whether the header may be sent with and without '?'.
    void add(int id, std::string_view pattern, bool query, bool command);

    struct Match {
        int id = -1;
        ScpiError error; // -113 when unknown, or when the '?' form is not allowed
    };

    // Resolves `unit` against the table; `path` is the compound-header context and is updated
    // on success (left unchanged by common commands and failures).
    Match resolve(const ProgramUnit &unit, std::vector<std::string> &path) const;

private:
    struct Node {
        std::string mnemonic;
        bool optional = false;
    };
    struct Entry {
        int id;
        bool common;
        std::vector<Node> nodes;
        bool query;
        bool command;
        std::string pattern;
    };
    static bool matches(const std::vector<Node> &pattern, std::size_t pi, const std::vector<std::string> &words, std::size_t wi);
    const Entry *find(bool common, const std::vector<std::string> &words) const;

    std::vector<Entry> m_entries;
};

} // namespace radar::protocol
