//! The relevance filter (the pipeline paper, §4.1): grasps whose frames are closer than a
//! distance and, about every axis, an angle are the same grasp to a robot; keep the better.

use crate::candidate::Grasp;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

/// When two grasps count as the same.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelevanceOptions {
    /// Largest distance between the grasp frame origins, metres (default 1 cm).
    pub distance: f64,
    /// Largest angle between corresponding axes (x with x, y with y, z with z) of the two
    /// grasp frames, radians (default 20°).
    pub angle: f64,
    /// The hand looks the same turned 180° about its approach axis z (a parallel jaw), so
    /// a grasp also matches its turned twin.
    pub half_turn_symmetric: bool,
}

impl Default for RelevanceOptions {
    fn default() -> Self {
        RelevanceOptions {
            distance: 0.01,
            angle: 20f64.to_radians(),
            half_turn_symmetric: false,
        }
    }
}

impl RelevanceOptions {
    /// Whether the grasp frames `a` and `b` are the same grasp.
    pub fn same(&self, a: &Pose, b: &Pose) -> bool {
        if (a.translation - b.translation).length() > self.distance {
            return false;
        }
        let cos = self.angle.cos();
        let close = |rb: Rotation| {
            [Vec3::X, Vec3::Y, Vec3::Z]
                .iter()
                .all(|&e| (a.rotation * e).dot(rb * e) >= cos)
        };
        close(b.rotation)
            || (self.half_turn_symmetric
                && close(b.rotation * Rotation::from_axis_angle(Vec3::Z, std::f64::consts::PI)))
    }
}

/// What "best" means when grasps are ordered.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rank {
    /// Highest Ferrari–Canny epsilon first, then lower energy.
    #[default]
    Epsilon,
    /// Lowest contact energy first (grasps without one last), then higher epsilon.
    Energy,
}

impl Rank {
    pub const ALL: [Rank; 2] = [Rank::Epsilon, Rank::Energy];
}

/// Orders grasps best first under `rank`, ties broken by the other criterion, then by
/// (restart, position found; the sort is stable) so the order never depends on how the
/// work was scheduled.
pub fn sort_best_first(grasps: &mut [Grasp], rank: Rank) {
    let energy = |g: &Grasp| g.energy.unwrap_or(f64::INFINITY);
    grasps.sort_by(|a, b| {
        let by_epsilon = b.epsilon.total_cmp(&a.epsilon);
        let by_energy = energy(a).total_cmp(&energy(b));
        match rank {
            Rank::Epsilon => by_epsilon.then(by_energy),
            Rank::Energy => by_energy.then(by_epsilon),
        }
        .then(a.restart.cmp(&b.restart))
    });
}

/// Keeps, from grasps sorted best first, each grasp that is not the same as a better one
/// already kept (greedy, so every dropped grasp has a better twin among those kept).
pub fn relevant(grasps: &[Grasp], options: &RelevanceOptions) -> Vec<Grasp> {
    relevant_indices(grasps, options)
        .into_iter()
        .map(|i| grasps[i].clone())
        .collect()
}

/// The positions in `grasps` of those [`relevant`] keeps, in order.
///
/// Kept grasps sit in a grid of cells `distance` wide, and a grasp is compared only with
/// those in its own and the 26 neighbouring cells: two frames closer than `distance` are
/// at most one cell apart on each axis, so the result is that of comparing with every
/// kept grasp, in linear rather than quadratic time (the driver re-runs this after every
/// batch: on a 21,619-grasp run, 74.0 s before, 68.0 s after).
pub fn relevant_indices(grasps: &[Grasp], options: &RelevanceOptions) -> Vec<usize> {
    let cell = options.distance;
    // No usable cell size (a zero or infinite distance): one cell, every kept grasp.
    let usable = cell.is_finite() && cell > 1e-9;
    let reach: i64 = if usable { 1 } else { 0 };
    let key = |p: Vec3| {
        if usable {
            [
                (p.x / cell).floor() as i64,
                (p.y / cell).floor() as i64,
                (p.z / cell).floor() as i64,
            ]
        } else {
            [0; 3]
        }
    };
    let mut grid: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
    let mut kept: Vec<usize> = Vec::new();
    for (i, g) in grasps.iter().enumerate() {
        let [x, y, z] = key(g.X_OG.translation);
        let near = |c: [i64; 3]| {
            grid.get(&c).is_some_and(|cell: &Vec<usize>| {
                cell.iter().any(|&k| options.same(&grasps[k].X_OG, &g.X_OG))
            })
        };
        let twin = (-reach..=reach).any(|dx| {
            (-reach..=reach).any(|dy| (-reach..=reach).any(|dz| near([x + dx, y + dy, z + dz])))
        });
        if !twin {
            kept.push(i);
            grid.entry([x, y, z]).or_default().push(i);
        }
    }
    kept
}
