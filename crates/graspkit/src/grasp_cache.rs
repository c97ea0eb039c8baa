//! The selection service's cache of stored grasps, emptied whenever the database changes.

use crate::db::open_db;
use crate::error::Result;
use graspkit_database::GraspDb;
use graspkit_grasp_file::GraspRecord;
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex};

/// An object's stored grasps for one gripper, as selection reads them.
pub(crate) struct StoredGrasps {
    pub gripper: String,
    pub grasps: Vec<GraspRecord>,
}

/// Most (object, gripper) entries kept: every object of a large database, yet bounded.
const CACHE_ENTRIES: usize = 1024;

/// The stored grasps of recently selected objects, valid while no other connection has
/// committed to the database (`PRAGMA data_version` on a connection of its own, which
/// never writes). Reading and parsing 150 grasps took 4 ms of a 5 ms request; a cache
/// hit costs a few microseconds. A `db import` or `db review` elsewhere empties it.
pub(crate) struct GraspCache {
    watch: Mutex<GraspDb>,
    entries: Mutex<Entries>,
}

/// The data version the entries are valid for, and the entries by (object, gripper).
type Entries = (i64, HashMap<(String, Option<String>), Arc<StoredGrasps>>);

impl GraspCache {
    pub(crate) fn open(db: &Path) -> Result<GraspCache> {
        let watch = open_db(db)?;
        let version = watch.data_version()?;
        Ok(GraspCache {
            watch: Mutex::new(watch),
            entries: Mutex::new((version, HashMap::new())),
        })
    }

    pub(crate) fn get(
        &self,
        object: &str,
        gripper: Option<&str>,
        load: impl FnOnce() -> Result<StoredGrasps>,
    ) -> Result<Arc<StoredGrasps>> {
        let version = self
            .watch
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .data_version()?;
        let key = (object.to_string(), gripper.map(str::to_string));
        {
            let mut e = self.entries.lock().unwrap_or_else(|p| p.into_inner());
            if e.0 != version {
                *e = (version, HashMap::new());
            }
            if let Some(hit) = e.1.get(&key) {
                return Ok(hit.clone());
            }
        }
        let loaded = Arc::new(load()?);
        let mut e = self.entries.lock().unwrap_or_else(|p| p.into_inner());
        if e.0 == version {
            if e.1.len() >= CACHE_ENTRIES {
                e.1.clear();
            }
            e.1.insert(key, loaded.clone());
        }
        Ok(loaded)
    }
}
