#include "sqlitedb.h"

#include "sqlitestatement.h"

#include <sqlite3.h>

namespace radar::recording {

SqliteDb::~SqliteDb() { close(); }

bool SqliteDb::open(const std::string &path, int flags, std::string &error)
{
    close();
    if (sqlite3_open_v2(path.c_str(), &m_db, flags | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) {
        error = m_db ? sqlite3_errmsg(m_db) : "out of memory";
        close();
        return false;
    }
    // The extended codes tell a full disk (SQLITE_FULL) from other write errors.
    sqlite3_extended_result_codes(m_db, 1);
    // A reader may meet a writer's lock for a moment (checkpoint); wait instead of failing.
    sqlite3_busy_timeout(m_db, 2000);
    return true;
}

void SqliteDb::close()
{
    if (m_db) {
        sqlite3_close_v2(m_db);
        m_db = nullptr;
    }
}

bool SqliteDb::exec(std::string_view sql, std::string &error)
{
    char *message = nullptr;
    const std::string text(sql);
    if (sqlite3_exec(m_db, text.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
        error = message ? message : sqlite3_errmsg(m_db);
        sqlite3_free(message);
        return false;
    }
    return true;
}

std::optional<std::int64_t> SqliteDb::queryInt(std::string_view sql, std::string &error)
{
    SqliteStatement stmt(m_db, sql);
    if (!stmt.ok()) {
        error = stmt.prepareError();
        return std::nullopt;
    }
    const int rc = stmt.step();
    if (rc == SQLITE_ROW)
        return stmt.columnInt(0);
    if (rc != SQLITE_DONE)
        error = sqlite3_errmsg(m_db);
    return std::nullopt;
}

bool SqliteDb::tableExists(std::string_view name, std::string &error)
{
    SqliteStatement stmt(m_db, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?1");
    if (!stmt.ok()) {
        error = stmt.prepareError();
        return false;
    }
    stmt.bindText(1, name);
    const int rc = stmt.step();
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
        error = sqlite3_errmsg(m_db);
    return rc == SQLITE_ROW;
}

bool SqliteDb::columnExists(std::string_view table, std::string_view column, std::string &error)
{
    SqliteStatement stmt(m_db, "SELECT 1 FROM pragma_table_info(?1) WHERE name=?2");
    if (!stmt.ok()) {
        error = stmt.prepareError();
        return false;
    }
    stmt.bindText(1, table);
    stmt.bindText(2, column);
    const int rc = stmt.step();
    if (rc != SQLITE_ROW && rc != SQLITE_DONE)
        error = sqlite3_errmsg(m_db);
    return rc == SQLITE_ROW;
}

std::string SqliteDb::lastError() const { return m_db ? sqlite3_errmsg(m_db) : "no database open"; }

int SqliteDb::lastErrorCode() const { return m_db ? sqlite3_extended_errcode(m_db) : SQLITE_MISUSE; }

} // namespace radar::recording
