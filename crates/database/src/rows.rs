//! One stored grasp as SQLite returns it, and its decoding into a [`StoredGrasp`]: the
//! JSON columns parsed and the pose checked once, so readers of stored grasps trust them.

use crate::error::DbError;
use crate::records::{Review, StoredGrasp};
use graspkit_grasp_file::{ContactRecord, GraspRecord, LiftRecord, PlannerRecord, QualityRecord};
use graspkit_spatial::PoseJson;
use std::collections::BTreeMap;

/// The columns of `GraspDb::grasps`'s query, in its order.
pub(crate) struct Row {
    id: i64,
    gripper: String,
    p: [f64; 3],
    q: [f64; 4],
    joints: String,
    width: Option<f64>,
    pregrasp_width: Option<f64>,
    quality: (f64, f64, bool),
    energy: Option<f64>,
    contacts: String,
    planner: (String, i64, i64),
    review: String,
    review_reason: Option<String>,
    pregrasp_joints: Option<String>,
    lift: Option<String>,
}

impl Row {
    pub(crate) fn read(r: &rusqlite::Row) -> rusqlite::Result<Row> {
        Ok(Row {
            id: r.get(0)?,
            gripper: r.get(1)?,
            p: [r.get(2)?, r.get(3)?, r.get(4)?],
            q: [r.get(5)?, r.get(6)?, r.get(7)?, r.get(8)?],
            joints: r.get(9)?,
            width: r.get(10)?,
            pregrasp_width: r.get(11)?,
            quality: (r.get(12)?, r.get(13)?, r.get(14)?),
            energy: r.get(15)?,
            contacts: r.get(16)?,
            planner: (r.get(17)?, r.get(18)?, r.get(19)?),
            review: r.get(20)?,
            review_reason: r.get(21)?,
            pregrasp_joints: r.get(22)?,
            lift: r.get(23)?,
        })
    }

    /// The grasp, or a `Corrupt` error naming the grasp and the column (`path`: the
    /// database's, for the message).
    pub(crate) fn decode(self, path: &str) -> Result<StoredGrasp, DbError> {
        let id = self.id;
        let corrupt = |what: &str, e: serde_json::Error| DbError::Corrupt {
            path: path.to_string(),
            message: format!("grasp {id}: stored {what} are not valid JSON: {e}"),
        };
        let joints: BTreeMap<String, f64> =
            serde_json::from_str(&self.joints).map_err(|e| corrupt("joints", e))?;
        let contacts: Vec<ContactRecord> =
            serde_json::from_str(&self.contacts).map_err(|e| corrupt("contacts", e))?;
        let pregrasp_joints: Option<BTreeMap<String, f64>> = self
            .pregrasp_joints
            .map(|j| serde_json::from_str(&j).map_err(|e| corrupt("pre-grasp joints", e)))
            .transpose()?;
        let lift: Option<LiftRecord> = self
            .lift
            .map(|l| serde_json::from_str(&l).map_err(|e| corrupt("lift-test results", e)))
            .transpose()?;
        let pose = PoseJson::from_arrays(self.p, self.q);
        graspkit_spatial::Pose::try_from(pose).map_err(|e| DbError::Corrupt {
            path: path.to_string(),
            message: format!("grasp {id}: stored pose: {e}"),
        })?;
        let (epsilon, volume, force_closure) = self.quality;
        Ok(StoredGrasp {
            id,
            gripper: self.gripper,
            record: GraspRecord {
                id: id as u64,
                pose,
                joints,
                width: self.width,
                pregrasp_width: self.pregrasp_width,
                pregrasp_joints,
                quality: QualityRecord {
                    epsilon,
                    volume,
                    force_closure,
                },
                energy: self.energy,
                contacts,
                planner: PlannerRecord {
                    name: self.planner.0,
                    seed: self.planner.1 as u64,
                    restart: self.planner.2 as u64,
                },
                lift,
            },
            review: Review::parse(&self.review),
            review_reason: self.review_reason,
        })
    }
}
