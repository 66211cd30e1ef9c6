#include "recordingschema.h"

#include <iterator>

namespace radar::recording {
namespace {

// Version 1, kept verbatim: migrations start from it and the old-version fixture is built with it.
constexpr const char *kDdlV1 = R"sql(
CREATE TABLE session(
  id INTEGER PRIMARY KEY CHECK (id = 1),
  format_version INTEGER NOT NULL,
  software_version TEXT NOT NULL,
  idn TEXT NOT NULL,
  source TEXT NOT NULL,
  start_ns INTEGER NOT NULL,
  start_utc TEXT NOT NULL);
CREATE TABLE configs(
  config_id INTEGER PRIMARY KEY,
  json TEXT NOT NULL,
  derived_json TEXT NOT NULL);
CREATE TABLE frames(
  idx INTEGER PRIMARY KEY,
  seq INTEGER NOT NULL,
  t_ns INTEGER NOT NULL,
  kind INTEGER NOT NULL,
  config_id INTEGER NOT NULL,
  x REAL, y REAL, z REAL, heading_deg REAL,
  sweeper_deg REAL, pan_deg REAL, tilt_deg REAL,
  count INTEGER NOT NULL,
  payload BLOB NOT NULL);
CREATE INDEX frames_seq ON frames(seq);
CREATE INDEX frames_t_ns ON frames(t_ns);
CREATE TABLE gaps(
  id INTEGER PRIMARY KEY,
  first_seq INTEGER NOT NULL,
  last_seq INTEGER NOT NULL,
  t_ns INTEGER NOT NULL);
CREATE TABLE poses(
  id INTEGER PRIMARY KEY,
  t_ns INTEGER NOT NULL,
  x REAL, y REAL, z REAL, heading_deg REAL,
  source TEXT NOT NULL DEFAULT '');
)sql";

// What version 2 adds to version 1; also the migration script.
constexpr const char *kDdlV1ToV2 = R"sql(
ALTER TABLE session ADD COLUMN scene_json TEXT NOT NULL DEFAULT '';
ALTER TABLE configs ADD COLUMN first_ns INTEGER NOT NULL DEFAULT 0;
CREATE TABLE device_angles(
  id INTEGER PRIMARY KEY,
  t_ns INTEGER NOT NULL,
  device TEXT NOT NULL,
  value REAL NOT NULL);
CREATE TABLE annotations(
  id INTEGER PRIMARY KEY,
  t_ns INTEGER NOT NULL,
  kind TEXT NOT NULL,
  text TEXT NOT NULL,
  seq INTEGER);
)sql";

// What version 3 changes: device_angles.value may be NULL, an angle that became unknown (a NaN
// on the frame). SQLite cannot drop NOT NULL in place, so the table is rebuilt with its rows.
constexpr const char *kDdlV2ToV3 = R"sql(
CREATE TABLE device_angles_v3(
  id INTEGER PRIMARY KEY,
  t_ns INTEGER NOT NULL,
  device TEXT NOT NULL,
  value REAL);
INSERT INTO device_angles_v3(id, t_ns, device, value) SELECT id, t_ns, device, value FROM device_angles;
DROP TABLE device_angles;
ALTER TABLE device_angles_v3 RENAME TO device_angles;
)sql";

// The steps from version 1: step i turns version i + 1 into version i + 2.
constexpr const char *kSteps[] = {kDdlV1ToV2, kDdlV2ToV3};
static_assert(std::size(kSteps) == kFormatVersion - 1, "one migration step per format version");

std::string steps(int fromVersion, int toVersion)
{
    std::string sql;
    for (int v = fromVersion; v < toVersion; ++v)
        sql += kSteps[v - 1];
    return sql;
}

std::string stamp(int version)
{
    return "PRAGMA user_version = " + std::to_string(version) + ";\nPRAGMA application_id = " +
           std::to_string(kApplicationId) + ";\n";
}

} // namespace

std::string RecordingSchema::ddl(int version)
{
    if (version < 1 || version > kFormatVersion)
        return {};
    return kDdlV1 + steps(1, version);
}

bool RecordingSchema::create(SqliteDb &db, std::string &error)
{
    const std::string sql = "BEGIN;\n" + ddl(kFormatVersion) + stamp(kFormatVersion) + "COMMIT;";
    if (!db.exec(sql, error)) {
        std::string ignored;
        db.exec("ROLLBACK", ignored);
        error = "cannot create the recording schema: " + error;
        return false;
    }
    return true;
}

bool RecordingSchema::migrate(SqliteDb &db, int fromVersion, std::string &error)
{
    if (fromVersion == kFormatVersion)
        return true;
    if (fromVersion < kOldestFormatVersion || fromVersion > kFormatVersion) {
        error = "no migration from format version " + std::to_string(fromVersion) + " (known: " +
                std::to_string(kOldestFormatVersion) + " to " + std::to_string(kFormatVersion) + ")";
        return false;
    }
    const std::string sql = "BEGIN IMMEDIATE;\n" + steps(fromVersion, kFormatVersion) +
                            "UPDATE session SET format_version = " + std::to_string(kFormatVersion) + ";\n" +
                            stamp(kFormatVersion) + "COMMIT;";
    if (!db.exec(sql, error)) {
        std::string ignored;
        db.exec("ROLLBACK", ignored);
        error = "cannot migrate the recording from format version " + std::to_string(fromVersion) + ": " + error;
        return false;
    }
    return true;
}

} // namespace radar::recording
