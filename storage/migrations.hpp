#pragma once
// Schema migrations. Each migration has a version number, runs in its own transaction and records itself in the
// table schema_version; migrate() applies the ones the database does not have yet, in order. A database written by
// a newer dragfleet (a version above latest_schema_version()) is refused rather than guessed at.
#include <string_view>
#include <vector>

#include "storage/database.hpp"

namespace dragfleet::storage {

struct Migration {
  int version;
  std::string_view description;
  std::string_view sql;
  /// The migration rebuilds a table (create new, copy, drop, rename): migrate() runs it with foreign-key
  /// enforcement off and checks every reference (PRAGMA foreign_key_check) before committing.
  bool rebuilds_tables = false;
};

/// All migrations, ascending versions starting at 1.
const std::vector<Migration>& migrations();
int latest_schema_version();

/// 0 for an empty database (no schema_version table).
int current_schema_version(Database& db);

/// Applies the pending migrations; returns the schema version afterwards. Throws StorageError if the database is
/// newer than this program. `applied_at_utc` is recorded with each migration applied.
int migrate(Database& db, std::string_view applied_at_utc);

}  // namespace dragfleet::storage
