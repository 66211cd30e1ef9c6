#pragma once
// An SQLite connection with RAII close and the few helpers the recorder and reader share.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;

namespace radar::recording {

class SqliteDb {
public:
    SqliteDb() = default;
    ~SqliteDb();
    SqliteDb(const SqliteDb &) = delete;
    SqliteDb &operator=(const SqliteDb &) = delete;

    // flags: SQLITE_OPEN_* (readonly or readwrite|create). URIs are accepted.
    bool open(const std::string &path, int flags, std::string &error);
    void close();
    bool isOpen() const { return m_db != nullptr; }
    sqlite3 *handle() const { return m_db; }

    // Runs one or more statements without results; false and SQLite's message on failure.
    bool exec(std::string_view sql, std::string &error);
    // First column of the first row as an integer; nullopt when there is no row or on error.
    std::optional<std::int64_t> queryInt(std::string_view sql, std::string &error);
    bool tableExists(std::string_view name, std::string &error);
    bool columnExists(std::string_view table, std::string_view column, std::string &error);

    std::string lastError() const;
    int lastErrorCode() const;

private:
    sqlite3 *m_db = nullptr;
};

} // namespace radar::recording
