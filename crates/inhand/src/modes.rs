//! Grasp modes (thesis §3.2.3): BOP moves an object only while each finger stays on one
//! smooth surface of it, so an object's grasps fall into modes — which surface each finger
//! touches — and no primitive sequence leads from one mode to another.
//!
//! The surfaces are the smooth patches of the object's hull as the [`crate::model`] sees
//! it, split where the hull bends by more than twice the planner's normal-alignment angle
//! α: an edge that bends by at most 2α can be rolled over with the belt within α of a face
//! on either side, one that bends more cannot (the model rejects a grasp whose contact is
//! more than α from every face there). A grasp's mode is the pair (patch under the −y
//! finger, patch under the +y finger); [`grasp_modes`] samples grasps with `Sample`
//! (Algorithm 1), groups them by mode and checks that grasps of one mode are connected by
//! planning between them.
//!
//! The mesh's own smooth [`Patches`] (same crease) are reported beside them: where a mode
//! spans several mesh surfaces, the model carries a finger across a concavity its hull
//! bridges — the thesis's indented cylinder (Fig. 3-7), whose side its sampling split in
//! two although a Z-translation crosses the indentation.

use crate::metric::grasp_distance;
use crate::plan::{InHandSpace, plan};
use graspkit_spatial::{Pose, Vec3, Xyz};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;
use std::time::{Duration, Instant};

/// Which smooth surface patch each finger touches: indices into the hull's patches
/// ([`crate::model::HeldObject::new`]) or the mesh's [`Patches`].
///
/// [`Patches`]: graspkit_geometry::Patches
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct ModeLabel {
    /// The patch under the finger on the −y side of G.
    pub low: usize,
    /// The patch under the finger on the +y side.
    pub high: usize,
}

impl fmt::Display for ModeLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}|{}", self.low, self.high)
    }
}

/// How far a hull contact may lie from the mesh faces it stands for, beyond the nearest
/// one, metres (the simulator's hull is simplified to support points, its faces chords of
/// the mesh's).
const PATCH_TOL: f64 = 5e-4;

impl InHandSpace {
    /// The mode of grasp `X_GO` (hull patches), or None when a side does not reach the
    /// belts.
    pub fn mode_of(&self, X_GO: &Pose) -> Option<ModeLabel> {
        let [low, high] = self.object.patches_at(X_GO)?;
        Some(ModeLabel { low, high })
    }

    /// The mesh surfaces under the fingers at grasp `X_GO` (patches of the mesh), or None
    /// when a side does not reach the belts.
    pub fn surfaces_of(&self, X_GO: &Pose) -> Option<ModeLabel> {
        let [low, high] = self.object.contacts_O(X_GO)?;
        let R_OG = X_GO.rotation.inverse();
        Some(ModeLabel {
            low: self.patch_at(low, R_OG * -Vec3::Y),
            high: self.patch_at(high, R_OG * Vec3::Y),
        })
    }

    /// The patch of the mesh face at `p_O` whose outward normal is nearest `out_O` (at an
    /// edge, the face the belt lies on).
    fn patch_at(&self, p_O: Vec3, out_O: Vec3) -> usize {
        let nearest = self.query.closest_point(p_O);
        let face = self
            .query
            .faces_at(p_O, nearest.distance + PATCH_TOL)
            .into_iter()
            .max_by(|a, b| a.1.dot(out_O).total_cmp(&b.1.dot(out_O)))
            .map_or(nearest.triangle, |f| f.0);
        self.patches.of_triangle[face]
    }
}

/// [`grasp_modes`]' settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeOptions {
    /// Valid grasps to sample.
    pub grasps: usize,
    /// Most draws of `Sample` (an object without valid grasps, like the thesis's square
    /// pyramid, ends here).
    pub max_draws: usize,
    /// Plans per mode from its first grasp to its next ones, to check they connect.
    pub connect: usize,
    /// Budget of each such plan.
    pub plan_time: Duration,
    pub seed: u64,
}

impl Default for ModeOptions {
    fn default() -> Self {
        ModeOptions {
            grasps: 200,
            max_draws: 20_000,
            connect: 3,
            plan_time: Duration::from_secs(2),
            seed: 0,
        }
    }
}

/// One mode of an object's grasp set.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    pub label: ModeLabel,
    /// Sampled grasps in it, and their share of all sampled grasps.
    pub grasps: usize,
    pub share: f64,
    /// Distinct pairs of mesh surfaces under the fingers among its grasps (more than one:
    /// the hull bridges a concavity, see the module documentation).
    pub surfaces: usize,
    /// Its first sampled grasp.
    #[serde(serialize_with = "crate::control::pose_json")]
    pub X_GO: Pose,
    /// At that grasp, the outward normal in O of the hull face under each finger (−y,
    /// +y): which sides of the object the mode holds.
    pub normals_O: [Xyz; 2],
    /// Plans from that grasp to the mode's next ones: tried and solved.
    pub plans_tried: usize,
    pub plans_solved: usize,
}

/// A plan asked between two modes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CrossMode {
    pub refused: bool,
    pub seconds: f64,
}

/// The modes of an object's grasp set, largest first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeReport {
    /// Smooth patches of the hull and of the mesh, and the crease angle that splits them,
    /// degrees.
    pub patches: usize,
    pub surfaces: usize,
    pub crease_deg: f64,
    /// Draws of `Sample`, and how many gave a valid grasp.
    pub draws: usize,
    pub grasps: usize,
    pub modes: Vec<Mode>,
    /// A plan between the first grasps of the two largest modes: whether it was refused as
    /// unreachable, and how long it took; None with fewer than two modes.
    pub cross_mode: Option<CrossMode>,
    pub seconds: f64,
}

/// Samples grasps, groups them by mode and plans within each mode (see the module
/// documentation). Deterministic for a seed.
pub fn grasp_modes(space: &mut InHandSpace, options: &ModeOptions) -> ModeReport {
    let began = Instant::now();
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut by_mode: BTreeMap<ModeLabel, Vec<Pose>> = BTreeMap::new();
    let (mut draws, mut grasps) = (0, 0);
    while grasps < options.grasps && draws < options.max_draws {
        draws += 1;
        let Some(X) = space.sample_grasp(&mut rng) else {
            continue;
        };
        if let Some(label) = space.mode_of(&X) {
            by_mode.entry(label).or_default().push(X);
            grasps += 1;
        }
    }
    let saved = space.settings;
    space.settings.time_limit = Some(options.plan_time);
    let mut modes: Vec<Mode> = by_mode
        .into_iter()
        .map(|(label, members)| {
            let (mut tried, mut solved) = (0, 0);
            // Distinct goals only: two samples of one grasp say nothing about connection.
            let goals = members[1..]
                .iter()
                .filter(|g| grasp_distance(g, &members[0]) > 2.0 * saved.tolerance)
                .take(options.connect);
            for (k, goal) in goals.enumerate() {
                tried += 1;
                let seed = options.seed ^ (k as u64 + 1);
                solved += usize::from(plan(space, &members[0], goal, seed).is_ok_and(|p| p.solved));
            }
            let surfaces: std::collections::BTreeSet<ModeLabel> = members
                .iter()
                .filter_map(|X| space.surfaces_of(X))
                .collect();
            Mode {
                label,
                grasps: members.len(),
                share: members.len() as f64 / grasps.max(1) as f64,
                surfaces: surfaces.len(),
                X_GO: members[0],
                normals_O: space
                    .object
                    .contact_faces(&members[0])
                    .map_or([Vec3::ZERO; 2], |f| f.map(|(_, n)| n))
                    .map(Xyz::from),
                plans_tried: tried,
                plans_solved: solved,
            }
        })
        .collect();
    modes.sort_by(|a, b| b.grasps.cmp(&a.grasps).then(a.label.cmp(&b.label)));
    let cross_mode = (modes.len() >= 2).then(|| {
        let t = Instant::now();
        let p = plan(space, &modes[0].X_GO, &modes[1].X_GO, options.seed);
        CrossMode {
            refused: p.is_ok_and(|p| p.unreachable),
            seconds: t.elapsed().as_secs_f64(),
        }
    });
    space.settings = saved;
    ModeReport {
        patches: space.object.patch_count(),
        surfaces: space.patches.len(),
        crease_deg: space.crease().to_degrees(),
        draws,
        grasps,
        modes,
        cross_mode,
        seconds: began.elapsed().as_secs_f64(),
    }
}
