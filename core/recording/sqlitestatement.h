#pragma once
// A prepared SQLite statement with RAII finalisation. Thin on purpose: the recorder and the
// reader keep their statements prepared for the whole session, so the per-frame cost is a
// reset, a few binds and one step.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace radar::recording {

class SqliteStatement {
public:
    SqliteStatement() = default;
    SqliteStatement(sqlite3 *db, std::string_view sql); // check ok() / error()
    ~SqliteStatement();
    SqliteStatement(SqliteStatement &&other) noexcept;
    SqliteStatement &operator=(SqliteStatement &&other) noexcept;
    SqliteStatement(const SqliteStatement &) = delete;
    SqliteStatement &operator=(const SqliteStatement &) = delete;

    bool ok() const { return m_stmt != nullptr; }
    const std::string &prepareError() const { return m_prepareError; }

    // Binding indices are 1-based, as in SQLite.
    void bindInt(int index, std::int64_t value);
    void bindDouble(int index, double value); // NaN is stored as NULL (SQLite's rule)
    void bindNull(int index);
    void bindText(int index, std::string_view text);
    void bindBlob(int index, std::span<const std::uint8_t> bytes);

    // SQLite result code of one step: SQLITE_ROW, SQLITE_DONE or an error.
    int step();
    void reset();

    std::int64_t columnInt(int column) const;
    double columnDouble(int column) const; // NULL reads as NaN
    bool columnIsNull(int column) const;
    std::string columnText(int column) const;
    std::span<const std::uint8_t> columnBlob(int column) const; // valid until the next step

private:
    sqlite3_stmt *m_stmt = nullptr;
    std::string m_prepareError;
};

} // namespace radar::recording
