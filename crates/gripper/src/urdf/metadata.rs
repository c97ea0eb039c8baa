//! The sidecar's grasp metadata applied to the URDF's tree: closing velocities,
//! underactuation, springs, eigengrasps, virtual contact sets, belts and the tendon.

use super::Sidecar;
use crate::error::GripperError;
use crate::model::{ActiveSurface, ContactSet, Eigengrasps, Joint, JointSpring, VirtualContact};
use crate::tendon::{Backstop, RoutePoint, Tendon};
use graspkit_spatial::Vec3;
use std::collections::HashMap;

/// What errors name: the two files and the root link.
pub(super) struct Names<'a> {
    pub urdf: &'a str,
    pub sidecar: &'a str,
    pub root: &'a str,
}

impl Names<'_> {
    fn err(&self, at: impl Into<String>, message: impl Into<String>) -> GripperError {
        GripperError::new(self.sidecar, at, message)
    }

    /// The index of the joint `name`, or an error at `at` in the sidecar.
    fn joint(&self, joints: &[Joint], name: &str, at: &str) -> Result<usize, GripperError> {
        joints.iter().position(|j| j.name == name).ok_or_else(|| {
            self.err(
                at,
                format!("no joint '{name}' under '{}' in {}", self.root, self.urdf),
            )
        })
    }

    /// The index of the link `name`, or an error at `at` in the sidecar.
    fn link(
        &self,
        index: &HashMap<String, usize>,
        name: &str,
        at: &str,
    ) -> Result<usize, GripperError> {
        index.get(name).copied().ok_or_else(|| {
            self.err(
                at,
                format!("no link '{name}' under '{}' in {}", self.root, self.urdf),
            )
        })
    }
}

/// Closing velocities, `keeps_closing` (mimic joints only) and springs.
pub(super) fn joint_metadata(
    side: &Sidecar,
    joints: &mut [Joint],
    n: &Names,
) -> Result<(), GripperError> {
    for (name, v) in &side.closing {
        let at = format!("closing.{name}");
        let j = n.joint(joints, name, &at)?;
        if !v.is_finite() {
            return Err(n.err(at, "must be a finite number"));
        }
        joints[j].closing_velocity = *v;
    }
    for name in &side.keeps_closing {
        let at = format!("keeps_closing.{name}");
        let j = n.joint(joints, name, &at)?;
        if joints[j].mimic.is_none() {
            return Err(n.err(at, "only a mimic joint can keep closing on its own"));
        }
        joints[j].keeps_closing = true;
    }
    for (name, sp) in &side.springs {
        let j = n.joint(joints, name, &format!("springs.{name}"))?;
        let backstop = sp.backstop.as_ref().map(|b| Backstop {
            angle: b.angle,
            stiffness: b.stiffness,
        });
        joints[j].spring = Some(JointSpring {
            stiffness: sp.stiffness,
            rest: sp.rest,
            backstop,
        });
    }
    Ok(())
}

/// The eigengrasp basis by joint name (joints not named: 0; the mean defaults to the
/// middle of each joint's limits).
pub(super) fn eigengrasps(
    side: &Sidecar,
    joints: &[Joint],
    n: &Names,
) -> Result<Eigengrasps, GripperError> {
    let mut mean: Vec<f64> = joints.iter().map(|j| 0.5 * (j.lower + j.upper)).collect();
    let Some(spec) = &side.eigengrasps else {
        return Ok(Eigengrasps {
            mean,
            basis: vec![],
            bounds: vec![],
        });
    };
    for (name, v) in &spec.mean {
        mean[n.joint(joints, name, &format!("eigengrasps.mean.{name}"))?] = *v;
    }
    let mut basis = Vec::new();
    for (i, e) in spec.basis.iter().enumerate() {
        let mut row = vec![0.0; joints.len()];
        for (name, v) in e {
            row[n.joint(joints, name, &format!("eigengrasps.basis[{i}].{name}"))?] = *v;
        }
        basis.push(row);
    }
    Ok(Eigengrasps {
        mean,
        basis,
        bounds: spec.bounds.iter().map(|b| (b[0], b[1])).collect(),
    })
}

/// The virtual contact sets, points and normals in their link's frame.
pub(super) fn contact_sets(
    side: &Sidecar,
    index: &HashMap<String, usize>,
    n: &Names,
) -> Result<Vec<ContactSet>, GripperError> {
    let mut sets = Vec::new();
    for (set, specs) in &side.contact_sets {
        let mut contacts = Vec::new();
        for (i, c) in specs.iter().enumerate() {
            let at = format!("contact_sets.{set}[{i}]");
            let link = n.link(index, &c.link, &format!("{at}.link"))?;
            let normal = Vec3::from(c.normal);
            if !(c.point.is_finite() && normal.is_finite() && normal.length() > 1e-9) {
                return Err(n.err(at, "point must be finite and normal non-zero"));
            }
            contacts.push(VirtualContact {
                link,
                p_L: c.point.into(),
                n_L: normal.normalize(),
            });
        }
        sets.push(ContactSet {
            name: set.clone(),
            contacts,
        });
    }
    Ok(sets)
}

/// The belts (active surfaces), frames in their link's frame.
pub(super) fn active_surfaces(
    side: &Sidecar,
    index: &HashMap<String, usize>,
    n: &Names,
) -> Result<Vec<ActiveSurface>, GripperError> {
    let mut surfaces = Vec::new();
    for (name, a) in &side.active_surfaces {
        let at = format!("active_surfaces.{name}");
        let link = n.link(index, &a.link, &format!("{at}.link"))?;
        let (normal, drive) = (Vec3::from(a.normal), Vec3::from(a.drive));
        let ok = normal.length() > 1e-9 && drive.length() > 1e-9;
        if !(ok && normal.is_finite() && drive.is_finite()) {
            return Err(n.err(at, "normal and drive must be non-zero"));
        }
        surfaces.push(ActiveSurface {
            name: name.clone(),
            link,
            p_L: a.center.into(),
            n_L: normal.normalize(),
            drive_L: drive.normalize(),
            length: a.length,
            width: a.width,
        });
    }
    Ok(surfaces)
}

/// The tendon's route by link name (checked further by [`crate::Gripper::with_tendon`]).
pub(super) fn tendon(
    side: &Sidecar,
    index: &HashMap<String, usize>,
    n: &Names,
) -> Result<Option<Tendon>, GripperError> {
    let Some(spec) = &side.tendon else {
        return Ok(None);
    };
    let mut route = Vec::with_capacity(spec.route.len());
    for (i, r) in spec.route.iter().enumerate() {
        let link = n.link(index, &r.link, &format!("tendon.route[{i}].link"))?;
        route.push(RoutePoint {
            link,
            p_L: r.point.into(),
        });
    }
    let (friction_mu, friction_wrap) = spec
        .friction
        .as_ref()
        .map_or((0.0, 0.0), |f| (f.mu, f.wrap));
    Ok(Some(Tendon {
        route,
        spool_radius: spec.spool_radius,
        max_tension: spec.max_tension,
        friction_mu,
        friction_wrap,
    }))
}
