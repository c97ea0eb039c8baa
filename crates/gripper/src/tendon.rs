//! A tendon-driven hand's cable (FROG, thesis §4.1.1): one cable routed over points fixed
//! to links, pulled by a spool; and the backstops that stiffen a flexure past a set angle.
//!
//! The cable's geometry is the transmission: its length `L(q)` is the sum of the
//! straight runs between consecutive route points, so a joint's moment arm is
//! `∂L/∂q_j` and no table of moment arms has to be kept in step with the links.

use crate::error::GripperError;
use crate::model::Gripper;
use graspkit_spatial::Vec3;

/// One point the cable passes over (a roller or guide), `p_L` in link `link`'s frame,
/// metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoutePoint {
    pub link: usize,
    pub p_L: Vec3,
}

/// The cable of a tendon-driven hand: anchored at `route[0]`, over every further point in
/// order, leaving toward the spool at the last point (which the spool's run does not
/// move: it must sit on a link rigidly attached to the mount).
#[derive(Clone, Debug, PartialEq)]
pub struct Tendon {
    pub route: Vec<RoutePoint>,
    /// Spool radius, metres (cable position p = spool angle × radius).
    pub spool_radius: f64,
    /// Largest tension the motor may pull with, N.
    pub max_tension: f64,
    /// Friction of the cable's sliding guide (a bowden tube): the capstan law
    /// `f_out = f_in · exp(±μ θ)` with coefficient `mu` over wrap angle `wrap` (rad).
    pub friction_mu: f64,
    pub friction_wrap: f64,
}

impl Tendon {
    /// The cable's length along its route (m) with `gripper`'s joints at `q`.
    pub fn length(&self, gripper: &Gripper, q: &[f64]) -> f64 {
        let X_EL = crate::kinematics::link_poses(gripper, q);
        let p: Vec<Vec3> = self.route.iter().map(|r| X_EL[r.link] * r.p_L).collect();
        p.windows(2).map(|w| (w[1] - w[0]).length()).sum()
    }

    /// Each joint's moment arm at `q`, `−∂L/∂q_j` (m, or 1 for a prismatic joint): the
    /// torque per newton of tension (central differences of [`Tendon::length`]).
    pub fn moment_arms(&self, gripper: &Gripper, q: &[f64]) -> Vec<f64> {
        let h = 1e-6;
        (0..q.len())
            .map(|j| {
                let mut a = q.to_vec();
                let mut b = q.to_vec();
                a[j] += h;
                b[j] -= h;
                -(self.length(gripper, &a) - self.length(gripper, &b)) / (2.0 * h)
            })
            .collect()
    }

    /// The ratio of the tension at the hand to the tension at the spool while the cable
    /// runs toward the spool (closing): `exp(-μ θ)`.
    pub fn closing_efficiency(&self) -> f64 {
        (-self.friction_mu * self.friction_wrap).exp()
    }
}

/// A stop behind a flexure: below `angle` (rad) the joint's stiffness rises by
/// `stiffness` (N·m/rad), as the links on either side of the flexure press together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Backstop {
    pub angle: f64,
    pub stiffness: f64,
}

impl Gripper {
    /// The cable, when the hand is tendon-driven.
    pub fn tendon(&self) -> Option<&Tendon> {
        self.tendon.as_ref()
    }

    /// The same gripper driven by `tendon`, checked: points on existing links, finite
    /// values, positive radius and tension, non-negative friction, the exit on the mount.
    pub fn with_tendon(mut self, tendon: Tendon) -> Result<Gripper, GripperError> {
        let err = |m: &str| GripperError::new(&self.name, "tendon", m);
        if tendon.route.len() < 2 {
            return Err(err("the route needs at least two points"));
        }
        for (i, p) in tendon.route.iter().enumerate() {
            if p.link >= self.links.len() || !p.p_L.is_finite() {
                return Err(GripperError::new(
                    &self.name,
                    format!("tendon.route[{i}]"),
                    "needs an existing link and a finite point",
                ));
            }
        }
        let exit = tendon.route[tendon.route.len() - 1].link;
        if !self.rigidly_mounted(exit) {
            return Err(err(
                "the last route point (where the cable leaves for the spool) must be on a link no joint moves",
            ));
        }
        let positive = |x: f64| x.is_finite() && x > 0.0;
        let non_negative = |x: f64| x.is_finite() && x >= 0.0;
        if !(positive(tendon.spool_radius) && positive(tendon.max_tension)) {
            return Err(err("spool_radius and max_tension must be positive"));
        }
        if !(non_negative(tendon.friction_mu) && non_negative(tendon.friction_wrap)) {
            return Err(err("friction mu and wrap must be finite and not negative"));
        }
        self.tendon = Some(tendon);
        Ok(self)
    }

    /// Whether only fixed joints lie between link `l` and the root.
    fn rigidly_mounted(&self, mut l: usize) -> bool {
        while let Some(j) = self.parent_joint(l) {
            if self.joints[j].kind != crate::model::JointKind::Fixed {
                return false;
            }
            l = self.joints[j].parent;
        }
        true
    }
}
