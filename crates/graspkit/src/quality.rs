//! Scoring a grasp given as contacts (`graspkit quality`): the contacts file and its report.

use crate::error::{Error, Result, read_text};
use graspkit_quality::{Contact, evaluate};
pub use graspkit_quality::{DEFAULT_EDGES, DEFAULT_MU};
use graspkit_spatial::{Vec3, Xyz};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Most contacts a contacts file may hold: a hand touches an object at tens of points;
/// the wrench-space hull grows much faster than linearly (10^4 contacts took 38 s).
pub const MAX_CONTACTS: usize = 256;

/// Largest `torque_scale` accepted (1/rho for rho = 1 µm): beyond it the torques
/// overflow nothing useful.
pub const MAX_TORQUE_SCALE: f64 = 1e6;

/// Largest edge count accepted: beyond this the cone is already a circle to 1e-4.
pub const MAX_EDGES: usize = 256;

/// The contacts file: contacts in the object frame O, normals pointing into the object
/// (normalised on read), torques multiplied by `torque_scale` (1/rho, 1/m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactsFile {
    pub center_of_mass: Xyz,
    pub torque_scale: f64,
    #[serde(default)]
    pub mu: Option<f64>,
    #[serde(default)]
    pub edges: Option<usize>,
    pub contacts: Vec<ContactEntry>,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactEntry {
    /// In O, metres.
    pub point: Xyz,
    /// Into the object; any length but zero.
    pub normal: Xyz,
}

/// The quality of a set of contacts.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QualityReport {
    pub force_closure: bool,
    /// Ferrari–Canny L1 epsilon (unitless, torques times `torque_scale`).
    pub epsilon: f64,
    /// 6-D volume of the grasp wrench space.
    pub volume: f64,
    /// Primitive wrenches: contacts × edges.
    pub wrenches: usize,
    pub rank: usize,
    #[serde(skip)]
    pub contacts: usize,
    #[serde(skip)]
    pub mu: f64,
    #[serde(skip)]
    pub edges: usize,
}

/// Checks the friction model: `mu` finite and not negative, 3 to [`MAX_EDGES`] edges.
pub fn check_friction(mu: f64, edges: usize) -> Result<()> {
    if !(mu.is_finite() && mu >= 0.0) {
        return Err(Error::bad_input(format!(
            "mu must be a finite number >= 0, got {mu}"
        )));
    }
    if !(3..=MAX_EDGES).contains(&edges) {
        return Err(Error::bad_input(format!(
            "edges must be between 3 and {MAX_EDGES}, got {edges}"
        )));
    }
    Ok(())
}

/// A point in O: finite and within [`graspkit_spatial::MAX_COORDINATE`] of the origin;
/// the error is the problem, for the caller to prefix with the field.
fn check_point(p: &Xyz) -> std::result::Result<(), String> {
    use graspkit_spatial::MAX_COORDINATE;
    if !p.is_finite() {
        return Err("has a non-finite component".into());
    }
    if [p.x, p.y, p.z].iter().any(|c| c.abs() > MAX_COORDINATE) {
        return Err(format!("lies more than {MAX_COORDINATE} m from the origin"));
    }
    Ok(())
}

/// Scores `file` (named `name` in errors); `mu` and `edges` override the file's.
pub fn contacts_quality(
    name: &str,
    file: &ContactsFile,
    mu: Option<f64>,
    edges: Option<usize>,
) -> Result<QualityReport> {
    let mu = mu.or(file.mu).unwrap_or(DEFAULT_MU);
    let edges = edges.or(file.edges).unwrap_or(DEFAULT_EDGES);
    check_friction(mu, edges).map_err(|e| e.context(name))?;
    if !(file.torque_scale.is_finite()
        && file.torque_scale > 0.0
        && file.torque_scale <= MAX_TORQUE_SCALE)
    {
        return Err(Error::bad_input(format!(
            "{name}: torque_scale must be a positive number (1/rho) up to {MAX_TORQUE_SCALE:e}, got {}",
            file.torque_scale
        )));
    }
    check_point(&file.center_of_mass)
        .map_err(|p| Error::bad_input(format!("{name}: center_of_mass {p}")))?;
    if file.contacts.len() > MAX_CONTACTS {
        return Err(Error::bad_input(format!(
            "{name}: contacts: {} contacts, at most {MAX_CONTACTS} allowed",
            file.contacts.len()
        )));
    }
    let mut contacts = Vec::with_capacity(file.contacts.len());
    for (i, c) in file.contacts.iter().enumerate() {
        check_point(&c.point)
            .map_err(|p| Error::bad_input(format!("{name}: contacts[{i}].point {p}")))?;
        let n = Vec3::from(c.normal);
        let len = n.length();
        if !(len.is_finite() && len > 1e-12) {
            return Err(Error::bad_input(format!(
                "{name}: contacts[{i}].normal must be a non-zero finite vector"
            )));
        }
        contacts.push(Contact::new(c.point.into(), n, mu));
    }
    let q = evaluate(
        &contacts,
        file.center_of_mass.into(),
        file.torque_scale,
        edges,
    );
    Ok(QualityReport {
        force_closure: q.force_closure,
        epsilon: q.epsilon,
        volume: q.volume,
        wrenches: q.wrenches,
        rank: q.rank,
        contacts: contacts.len(),
        mu,
        edges,
    })
}

/// `graspkit quality FILE`: reads and scores a contacts file.
pub fn quality_of_file(
    path: &Path,
    mu: Option<f64>,
    edges: Option<usize>,
) -> Result<QualityReport> {
    let name = path.display().to_string();
    let text = read_text(path)?;
    let file: ContactsFile =
        serde_json::from_str(&text).map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
    contacts_quality(&name, &file, mu, edges)
}

/// Scores many grasps at once, in parallel on the caller's rayon pool (results in input
/// order, the same whatever the thread count); `mu` and `edges` override each grasp's.
/// The first bad grasp fails the batch, named `grasps[i]`.
pub fn contacts_quality_batch(
    grasps: &[ContactsFile],
    mu: Option<f64>,
    edges: Option<usize>,
) -> Result<Vec<QualityReport>> {
    use rayon::prelude::*;
    // Collected in full first so the error reported is the lowest index's, not the
    // first a worker happened to meet.
    let all: Vec<Result<QualityReport>> = grasps
        .par_iter()
        .enumerate()
        .map(|(i, f)| contacts_quality(&format!("grasps[{i}]"), f, mu, edges))
        .collect();
    all.into_iter().collect()
}
