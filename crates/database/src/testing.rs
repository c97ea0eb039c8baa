//! Helpers for tests of schema handling (not part of the API).

/// Sets `PRAGMA user_version` directly (a database "from the future").
pub fn set_user_version(path: &std::path::Path, version: i64) -> rusqlite::Result<()> {
    let conn = rusqlite::Connection::open(path)?;
    conn.pragma_update(None, "user_version", version)
}

/// Creates a database at an old schema `version` (its first migrations only).
pub fn create_at_version(path: &std::path::Path, version: usize) -> rusqlite::Result<()> {
    let conn = rusqlite::Connection::open(path)?;
    for m in &crate::schema::MIGRATIONS[..version] {
        conn.execute_batch(m)?;
    }
    conn.pragma_update(None, "user_version", version as i64)
}

/// Runs raw SQL (to fill an old-version database in a test).
pub fn execute(path: &std::path::Path, sql: &str) -> rusqlite::Result<()> {
    rusqlite::Connection::open(path)?.execute_batch(sql)
}
