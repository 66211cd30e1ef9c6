#pragma once
// The recording file format: SQLite, WAL journal, PRAGMA user_version = format version,
// PRAGMA application_id = kApplicationId. docs/recording-format.md documents every table.
//
// Version history
//   1: session, configs, frames, gaps, poses.
//   2: adds device_angles and annotations, session.scene_json and configs.first_ns.
//   3: device_angles.value may be NULL: an angle that became unknown (NaN on the frame).

#include "sqlitedb.h"

#include <string>

namespace radar::recording {

inline constexpr int kFormatVersion = 3;
inline constexpr int kOldestFormatVersion = 1;
inline constexpr int kApplicationId = 0x52445243; // "RDRC"

class RecordingSchema {
public:
    // The DDL of one format version (1 to kFormatVersion): tests build old files with it.
    static std::string ddl(int version);
    // Creates the current schema in an empty database and stamps its version.
    static bool create(SqliteDb &db, std::string &error);
    // Upgrades a file of an older version in place, in one transaction (all or nothing).
    static bool migrate(SqliteDb &db, int fromVersion, std::string &error);
};

} // namespace radar::recording
