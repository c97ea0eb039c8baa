//! Reading stored objects and grasps: summaries, grasps best first, one grasp, the export
//! as a grasp file.

use crate::{DbError, FORMAT, GraspDb, GripperSummary, ObjectSummary, StoredGrasp, rows};
use graspkit_grasp_file::{GraspFile, GripperInfo, ObjectInfo, QualityModelRecord};
use graspkit_spatial::Xyz;
use rusqlite::{OptionalExtension, params};

impl GraspDb {
    /// Every object with its grasp counts per gripper, by name.
    pub fn objects(&self) -> Result<Vec<ObjectSummary>, DbError> {
        let mut stmt = self
            .conn
            .prepare(
                "SELECT o.name, o.mesh, o.mesh_sha256, g.name, COUNT(s.id),
                        SUM(s.review = 'accepted'), SUM(s.review = 'rejected'), o.mass,
                        SUM(s.lift IS NOT NULL),
                        SUM(json_extract(s.lift, '$.verdict') = 'held')
                 FROM objects o
                 LEFT JOIN grasps s ON s.object_id = o.id
                 LEFT JOIN grippers g ON g.id = s.gripper_id
                 GROUP BY o.id, g.id ORDER BY o.name, g.name",
            )
            .map_err(self.err())?;
        let rows = stmt
            .query_map([], |r| {
                Ok((
                    r.get::<_, String>(0)?,
                    r.get::<_, String>(1)?,
                    r.get::<_, Option<String>>(2)?,
                    r.get::<_, Option<String>>(3)?,
                    r.get::<_, i64>(4)?,
                    r.get::<_, Option<i64>>(5)?.unwrap_or(0),
                    r.get::<_, Option<i64>>(6)?.unwrap_or(0),
                    r.get::<_, Option<f64>>(7)?,
                    [
                        r.get::<_, Option<i64>>(8)?.unwrap_or(0),
                        r.get::<_, Option<i64>>(9)?.unwrap_or(0),
                    ],
                ))
            })
            .map_err(self.err())?;
        let mut out: Vec<ObjectSummary> = Vec::new();
        for row in rows {
            let (name, mesh, sha, gripper, n, acc, rej, mass, [tested, held]) =
                row.map_err(self.err())?;
            if out.last().is_none_or(|o| o.name != name) {
                out.push(ObjectSummary {
                    name,
                    mesh,
                    mesh_sha256: sha,
                    mass,
                    grippers: vec![],
                });
            }
            if let (Some(g), Some(o)) = (gripper, out.last_mut()) {
                o.grippers.push(GripperSummary {
                    gripper: g,
                    grasps: n as u64,
                    accepted: acc as u64,
                    rejected: rej as u64,
                    lift_tested: tested as u64,
                    lift_held: held as u64,
                });
            }
        }
        Ok(out)
    }

    /// The stored grasps of `object` (for `gripper`, or all), best epsilon first, ties by
    /// id; rejected grasps only with `include_rejected`.
    pub fn grasps(
        &self,
        object: &str,
        gripper: Option<&str>,
        include_rejected: bool,
    ) -> Result<Vec<StoredGrasp>, DbError> {
        self.select_grasps(object, gripper, include_rejected, None, None)
    }

    /// The best `limit` grasps of `object` (all grippers, rejected ones too) and how many
    /// it has in all: what a viewer lists without holding a huge set in memory.
    pub fn best_grasps(
        &self,
        object: &str,
        limit: usize,
    ) -> Result<(Vec<StoredGrasp>, usize), DbError> {
        let id = self.object_id(object)?;
        let total: i64 = self
            .conn
            .query_row(
                "SELECT COUNT(*) FROM grasps WHERE object_id = ?1",
                [id],
                |r| r.get(0),
            )
            .map_err(self.err())?;
        let limit = i64::try_from(limit).unwrap_or(i64::MAX);
        let grasps = self.select_grasps(object, None, true, None, Some(limit))?;
        Ok((grasps, total as usize))
    }

    /// Grasp `id` of `object` (rejected or not).
    pub fn grasp(&self, object: &str, id: i64) -> Result<StoredGrasp, DbError> {
        self.select_grasps(object, None, true, Some(id), None)?
            .pop()
            .ok_or_else(|| DbError::NoGrasp {
                path: self.path.clone(),
                id,
            })
    }

    fn select_grasps(
        &self,
        object: &str,
        gripper: Option<&str>,
        include_rejected: bool,
        id: Option<i64>,
        limit: Option<i64>,
    ) -> Result<Vec<StoredGrasp>, DbError> {
        self.object_id(object)?;
        let mut stmt = self
            .conn
            .prepare_cached(
                "SELECT s.id, g.name, s.px, s.py, s.pz, s.qx, s.qy, s.qz, s.qw, s.joints, s.width,
                        s.pregrasp_width, s.epsilon, s.volume, s.force_closure, s.energy,
                        s.contacts, s.planner, s.seed, s.restart, s.review, s.review_reason,
                        s.pregrasp_joints, s.lift
                 FROM grasps s JOIN objects o ON o.id = s.object_id
                 JOIN grippers g ON g.id = s.gripper_id
                 WHERE o.name = ?1 AND (?2 IS NULL OR g.name = ?2)
                   AND (?3 OR s.review != 'rejected') AND (?4 IS NULL OR s.id = ?4)
                 ORDER BY s.epsilon DESC, s.id LIMIT ?5",
            )
            .map_err(self.err())?;
        let rows = stmt
            .query_map(
                params![object, gripper, include_rejected, id, limit.unwrap_or(-1)],
                rows::Row::read,
            )
            .map_err(self.err())?;
        let mut out = Vec::new();
        for row in rows {
            out.push(row.map_err(self.err())?.decode(&self.path)?);
        }
        Ok(out)
    }

    pub(crate) fn object_id(&self, name: &str) -> Result<i64, DbError> {
        let id: Option<i64> = self
            .conn
            .query_row("SELECT id FROM objects WHERE name = ?1", [name], |r| {
                r.get(0)
            })
            .optional()
            .map_err(self.err())?;
        id.ok_or_else(|| {
            let known = self
                .objects()
                .map(|os| {
                    os.into_iter()
                        .map(|o| o.name)
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .unwrap_or_default();
            DbError::NoObject {
                path: self.path.clone(),
                name: name.to_string(),
                known: if known.is_empty() {
                    "none".into()
                } else {
                    known
                },
            }
        })
    }

    /// The object's grasps (for `gripper`, or the gripper with most grasps) as a grasp
    /// file, best first, with database ids as grasp ids; rejected grasps left out.
    pub fn export(&self, object: &str, gripper: Option<&str>) -> Result<GraspFile, DbError> {
        let info = self.object_info(object)?;
        let (gripper, quality_model) = self.gripper_and_quality_model(object, gripper)?;
        let grasps = self
            .grasps(object, Some(&gripper), false)?
            .into_iter()
            .map(|s| s.record)
            .collect();
        Ok(GraspFile {
            format: FORMAT.to_string(),
            object: info,
            gripper: GripperInfo { name: gripper },
            quality_model,
            grasps,
        })
    }

    /// The gripper an export of `object` takes (`gripper`, or the one with most grasps) and
    /// the quality model its grasps were scored with, without reading the grasps.
    pub fn gripper_and_quality_model(
        &self,
        object: &str,
        gripper: Option<&str>,
    ) -> Result<(String, Option<QualityModelRecord>), DbError> {
        let id = self.object_id(object)?;
        let gripper = match gripper {
            Some(g) => g.to_string(),
            None => self
                .conn
                .query_row(
                    "SELECT g.name FROM grasps s JOIN grippers g ON g.id = s.gripper_id
                     WHERE s.object_id = ?1 GROUP BY g.id ORDER BY COUNT(*) DESC, g.name LIMIT 1",
                    [id],
                    |r| r.get(0),
                )
                .optional()
                .map_err(self.err())?
                .unwrap_or_default(),
        };
        let quality_model: Option<QualityModelRecord> = self
            .conn
            .query_row(
                "SELECT s.mu, s.edges, s.rho FROM grasps s JOIN grippers g ON g.id = s.gripper_id
                 WHERE s.object_id = ?1 AND g.name = ?2 AND s.mu IS NOT NULL LIMIT 1",
                params![id, gripper],
                |r| {
                    Ok(QualityModelRecord {
                        mu: r.get(0)?,
                        edges: r.get::<_, i64>(1)? as usize,
                        rho: r.get(2)?,
                    })
                },
            )
            .optional()
            .map_err(self.err())?;
        Ok((gripper, quality_model))
    }

    /// The object as its grasp file named it: mesh path (as written there), scale and
    /// centre of mass (O, metres).
    pub fn object_info(&self, object: &str) -> Result<ObjectInfo, DbError> {
        let id = self.object_id(object)?;
        let (mesh, scale, com): (String, f64, [f64; 3]) = self
            .conn
            .query_row(
                "SELECT mesh, scale, com_x, com_y, com_z FROM objects WHERE id = ?1",
                [id],
                |r| Ok((r.get(0)?, r.get(1)?, [r.get(2)?, r.get(3)?, r.get(4)?])),
            )
            .map_err(self.err())?;
        Ok(ObjectInfo {
            name: object.to_string(),
            mesh,
            scale,
            center_of_mass: Xyz {
                x: com[0],
                y: com[1],
                z: com[2],
            },
        })
    }
}
