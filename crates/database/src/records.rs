//! What the database stores and answers besides grasp records: review states, object
//! summaries and properties, import reports.

use graspkit_grasp_file::GraspRecord;

/// What a human reviewer said of a grasp.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Review {
    Pending,
    Accepted,
    Rejected,
}

impl Review {
    pub fn as_str(self) -> &'static str {
        match self {
            Review::Pending => "pending",
            Review::Accepted => "accepted",
            Review::Rejected => "rejected",
        }
    }

    pub(crate) fn parse(s: &str) -> Review {
        match s {
            "accepted" => Review::Accepted,
            "rejected" => Review::Rejected,
            _ => Review::Pending,
        }
    }
}

/// One object in the database with its grasp counts.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSummary {
    pub name: String,
    pub mesh: String,
    pub mesh_sha256: Option<String>,
    pub mass: Option<f64>,
    /// Per gripper, by name.
    pub grippers: Vec<GripperSummary>,
}

/// One gripper's grasps of an object: how many, how reviewed, how lift-tested (`graspkit
/// db list --json`, `GET /objects`).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct GripperSummary {
    pub gripper: String,
    pub grasps: u64,
    pub accepted: u64,
    pub rejected: u64,
    /// Grasps with a stored lift-test verdict (`plan --validate`, `simulate lift --db`),
    /// and of those the ones held.
    pub lift_tested: u64,
    pub lift_held: u64,
}

/// A stored grasp: its database id, the record as in a grasp file, and its review.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredGrasp {
    pub id: i64,
    pub gripper: String,
    pub record: GraspRecord,
    pub review: Review,
    pub review_reason: Option<String>,
}

/// What is known of an object beyond the grasp file: its mesh's content hash and mass
/// properties (uniform density), when the mesh was at hand.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjectProperties {
    /// SHA-256 of the mesh file, hex.
    pub mesh_sha256: Option<String>,
    /// m³, kg/m³, kg, and the inertia about the centre of mass (kg·m², rows, axes of O).
    pub volume: Option<f64>,
    pub density: Option<f64>,
    pub mass: Option<f64>,
    pub inertia: Option<[[f64; 3]; 3]>,
    /// Where the mass properties came from (`mesh` or `convex_hull`).
    pub mass_source: Option<String>,
}

/// What an import did.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportReport {
    pub object: String,
    pub gripper: String,
    pub imported: u64,
    /// Grasps of the same object and gripper removed first (`replace`).
    pub replaced: u64,
}
