//! Grasp quality from contacts.
//!
//! - [`Contact`], [`tangent_basis`], [`friction_cone_edges`]: hard-finger contacts and their
//!   linearised Coulomb cones, with the fixed tangent basis of CONVENTIONS.md.
//! - [`primitive_wrenches`], [`grasp_map`], [`wrench_rank`].
//! - [`epsilon_l1`] (fast, exact), [`epsilon_l1_qhull`] (reference, full hull),
//!   [`epsilon_linf`], [`gws_volume`], [`force_closure_pretest`] (cheap, necessary
//!   condition), [`force_closure_lp`] (exact, by linear programming, independent of hulls).
//! - [`evaluate`]: everything the CLI reports for a grasp, as a [`GraspQuality`].
//! - [`SupportMap`] and [`expanding_polytope::boundary_distance`]: the exact ball-in-convex-set
//!   algorithm behind the epsilons, usable on any 6-D set given by its support mapping.
//!
//! ```
//! use graspkit_quality::{Contact, evaluate};
//! use graspkit_spatial::Vec3;
//! // Four contacts at the vertices of a regular tetrahedron, pushing toward the centre.
//! let s = 1.0 / 3f64.sqrt();
//! let contacts: Vec<Contact> = [[1., 1., 1.], [1., -1., -1.], [-1., 1., -1.], [-1., -1., 1.]]
//!     .iter()
//!     .map(|p| { let p = Vec3::from_array(*p) * s; Contact::new(p, -p, 0.5) })
//!     .collect();
//! let q = evaluate(&contacts, Vec3::ZERO, 1.0, 8);
//! assert!(q.force_closure);
//! assert!((q.epsilon - 0.343027).abs() < 1e-6);
//! ```

pub mod contact;
pub mod epsilon;
pub mod expanding_polytope;
pub mod force_closure_lp;
pub mod qhull_hull;
pub mod support;
pub mod wrench;

pub use contact::{Contact, DEFAULT_EDGES, DEFAULT_MU, friction_cone_edges, tangent_basis};
pub use epsilon::{
    epsilon_l1, epsilon_l1_qhull, epsilon_linf, force_closure_pretest, gws_volume, minkowski_points,
};
pub use force_closure_lp::{LpForceClosure, force_closure_lp};
pub use support::SupportMap;
pub use wrench::{Wrench, grasp_map, primitive_wrenches, wrench_rank};

use graspkit_spatial::Vec3;

/// The model the metric scores a grasp under: Coulomb friction `mu` at every contact,
/// `edges` per linearised friction cone, and `torque_scale` (1/m), the factor torques are
/// multiplied by so that they compare with forces — 1/ρ, ρ the object's torque scale
/// length (CONVENTIONS.md; `graspkit_geometry`'s mass properties). Grasp files store ρ
/// itself (`graspkit_grasp_file::QualityModelRecord`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QualityModel {
    pub mu: f64,
    pub edges: usize,
    /// 1/ρ, 1/metres.
    pub torque_scale: f64,
}

impl QualityModel {
    /// The model with torque scale 1/`rho`.
    pub fn with_rho(mu: f64, edges: usize, rho: f64) -> QualityModel {
        QualityModel {
            mu,
            edges,
            torque_scale: 1.0 / rho,
        }
    }

    /// ρ, metres.
    pub fn rho(&self) -> f64 {
        1.0 / self.torque_scale
    }
}

/// The quality report of one grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspQuality {
    /// The origin is strictly inside the L1 grasp wrench space (`epsilon > 0`).
    pub force_closure: bool,
    /// Ferrari–Canny L1 epsilon (unitless with torque scale 1/rho).
    pub epsilon: f64,
    /// 6-D volume of the L1 grasp wrench space.
    pub volume: f64,
    /// Number of primitive wrenches (contacts × edges).
    pub wrenches: usize,
    /// Rank of the wrench set (6 needed for force closure).
    pub rank: usize,
}

/// Epsilon, force closure, GWS volume and rank of a grasp. `center` (in O, metres) is the
/// torque reference, normally the centre of mass; `torque_scale` multiplies torques
/// (normally 1/rho, 1/metres); `edges` is the cone's edge count.
pub fn evaluate(
    contacts: &[Contact],
    center: Vec3,
    torque_scale: f64,
    edges: usize,
) -> GraspQuality {
    let w = primitive_wrenches(contacts, center, torque_scale, edges);
    let epsilon = epsilon_l1(&w);
    GraspQuality {
        force_closure: epsilon > 0.0,
        epsilon,
        volume: gws_volume(&w),
        wrenches: w.len(),
        rank: wrench_rank(&w),
    }
}
