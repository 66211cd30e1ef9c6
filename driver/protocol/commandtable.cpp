#include "commandtable.h"

#include "scpitoken.h"

namespace radar::protocol {

void CommandTable::add(int id, std::string_view pattern, bool query, bool command)
{
    Entry e{id, false, {}, query, command, std::string(pattern)};
    std::string_view p = pattern;
    if (!p.empty() && p.front() == '*') {
        e.common = true;
        p.remove_prefix(1);
    }
    // "SYSTem:ERRor[:NEXT]" -> SYSTem, ERRor, NEXT (optional)
    std::size_t i = 0;
    while (i < p.size()) {
        bool optional = false;
        if (p[i] == '[') {
            optional = true;
            ++i;
        }
        if (i < p.size() && p[i] == ':')
            ++i;
        std::size_t end = p.find_first_of(":[]", i);
        if (end == std::string_view::npos)
            end = p.size();
        e.nodes.push_back({std::string(p.substr(i, end - i)), optional});
        i = end;
        if (i < p.size() && p[i] == ']')
            ++i;
    }
    m_entries.push_back(std::move(e));
}

bool CommandTable::matches(const std::vector<Node> &pattern, std::size_t pi, const std::vector<std::string> &words, std::size_t wi)
{
    if (pi == pattern.size())
        return wi == words.size();
    if (wi < words.size() && matchesMnemonic(words[wi], pattern[pi].mnemonic) && matches(pattern, pi + 1, words, wi + 1))
        return true;
    return pattern[pi].optional && matches(pattern, pi + 1, words, wi);
}

const CommandTable::Entry *CommandTable::find(bool common, const std::vector<std::string> &words) const
{
    for (const Entry &e : m_entries) {
        if (e.common == common && matches(e.nodes, 0, words, 0))
            return &e;
    }
    return nullptr;
}

CommandTable::Match CommandTable::resolve(const ProgramUnit &unit, std::vector<std::string> &path) const
{
    Match m;
    const Entry *entry = nullptr;
    std::vector<std::string> resolved;
    if (unit.common) {
        entry = find(true, unit.nodes);
    } else {
        if (!unit.rooted && !path.empty()) {
            resolved = path;
            resolved.insert(resolved.end(), unit.nodes.begin(), unit.nodes.end());
            entry = find(false, resolved);
        }
        if (!entry) {
            resolved = unit.nodes;
            entry = find(false, resolved);
        }
    }
    if (!entry) {
        m.error = {code::UndefinedHeader, "unknown header " + excerpt(unit.header) +
                                              "; see SYSTem:HELP:HEADers? for the known ones"};
        return m;
    }
    if (unit.query && !entry->query) {
        m.error = {code::UndefinedHeader, excerpt(unit.header) + " is a command only; send it without '?'"};
        return m;
    }
    if (!unit.query && !entry->command) {
        m.error = {code::UndefinedHeader, excerpt(unit.header) + " is a query only; send it with '?'"};
        return m;
    }
    m.id = entry->id;
    if (!unit.common) {
        resolved.pop_back();
        path = std::move(resolved);
    }
    return m;
}

} // namespace radar::protocol
