#include "framecursor.h"

#include "framerow.h"

#include <sqlite3.h>

namespace radar::recording {

FrameCursor::FrameCursor(sqlite3 *db, std::uint64_t fromIndex)
    : m_db(db), m_stmt(db, std::string("SELECT ") + kFrameColumns + " FROM frames WHERE idx >= ?1 ORDER BY idx"),
      m_index(fromIndex)
{
    m_stmt.bindInt(1, static_cast<std::int64_t>(fromIndex));
}

bool FrameCursor::next(Frame &frame, std::string &error)
{
    error.clear();
    if (!m_stmt.ok()) {
        error = m_db ? "cannot read frames: " + m_stmt.prepareError() : "the cursor is not attached to a recording";
        return false;
    }
    const int rc = m_stmt.step();
    if (rc == SQLITE_DONE)
        return false;
    if (rc != SQLITE_ROW) {
        error = "cannot read frame " + std::to_string(m_index) + ": " + sqlite3_errmsg(m_db);
        return false;
    }
    if (!frameFromRow(m_stmt, frame, error))
        return false;
    m_index = static_cast<std::uint64_t>(m_stmt.columnInt(0)) + 1;
    return true;
}

} // namespace radar::recording
