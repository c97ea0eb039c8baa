//! Checking a gripper description before [`Gripper::new`](crate::Gripper::new) builds it:
//! unique names, links and joints that exist, one parent per link, finite limits in
//! order, unit axes, sound mimics, springs and efforts, a tree hanging from the root, and
//! eigengrasps and contact sets that fit. Errors name the source and the element.

use crate::error::GripperError;
use crate::model::{ContactSet, Eigengrasps, Joint, JointKind, Link};

/// The checks, with the source (file or built-in name) errors name.
pub(crate) struct Check<'a> {
    pub source: &'a str,
}

impl Check<'_> {
    fn err(&self, element: impl Into<String>, message: impl Into<String>) -> GripperError {
        GripperError::new(self.source, element, message)
    }

    /// At least one link, no two with one name.
    pub fn links(&self, links: &[Link]) -> Result<(), GripperError> {
        if links.is_empty() {
            return Err(self.err("links", "a gripper needs at least one link"));
        }
        for (i, l) in links.iter().enumerate() {
            if links[..i].iter().any(|o| o.name == l.name) {
                return Err(self.err(format!("link '{}'", l.name), "duplicate link name"));
            }
        }
        Ok(())
    }

    /// Every joint on its own; returns each link's parent joint.
    pub fn joints(
        &self,
        links: &[Link],
        joints: &[Joint],
    ) -> Result<Vec<Option<usize>>, GripperError> {
        let n = links.len();
        let mut parent_joint = vec![None; n];
        for (j, joint) in joints.iter().enumerate() {
            let el = || format!("joint '{}'", joint.name);
            if joints[..j].iter().any(|o| o.name == joint.name) {
                return Err(self.err(el(), "duplicate joint name"));
            }
            if joint.parent >= n || joint.child >= n {
                return Err(self.err(el(), "parent or child link does not exist"));
            }
            if joint.child == 0 {
                return Err(self.err(
                    el(),
                    format!("the root link '{}' cannot be a child", links[0].name),
                ));
            }
            if parent_joint[joint.child].is_some() {
                let child = &links[joint.child].name;
                return Err(self.err(el(), format!("link '{child}' has two parent joints")));
            }
            parent_joint[joint.child] = Some(j);
            self.joint(joint).map_err(|m| self.err(el(), m))?;
            self.mimic(joints, j).map_err(|m| self.err(el(), m))?;
        }
        Ok(parent_joint)
    }

    /// Limits, axis, origin, closing velocity, effort and spring of one joint.
    fn joint(&self, joint: &Joint) -> Result<(), String> {
        let (lo, hi) = (joint.lower, joint.upper);
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(format!("limits must be finite, got [{lo}, {hi}]"));
        }
        if lo > hi {
            return Err(format!("inverted limits: lower {lo} > upper {hi}"));
        }
        if joint.kind != JointKind::Fixed {
            let len = joint.axis.length();
            if !(len.is_finite() && (len - 1.0).abs() < 1e-6) {
                return Err("the axis must be a unit vector".into());
            }
        }
        if !joint.X_PJ.is_finite() || !joint.closing_velocity.is_finite() {
            return Err("origin and closing velocity must be finite".into());
        }
        if let Some(e) = joint.effort
            && !(e.is_finite() && e > 0.0 && joint.kind != JointKind::Fixed)
        {
            return Err(format!(
                "effort must be a positive finite number on a moving joint, got {e}"
            ));
        }
        if let Some(sp) = joint.spring
            && !(sp.stiffness.is_finite() && sp.stiffness >= 0.0 && sp.rest.is_finite())
        {
            return Err(format!(
                "spring stiffness must be finite and >= 0 and its rest finite, got {} and {}",
                sp.stiffness, sp.rest
            ));
        }
        if let Some(b) = joint.spring.and_then(|s| s.backstop)
            && !(b.angle.is_finite() && b.stiffness.is_finite() && b.stiffness > 0.0)
        {
            return Err(format!(
                "spring backstop needs a finite angle and a positive stiffness, got {} and {}",
                b.angle, b.stiffness
            ));
        }
        Ok(())
    }

    /// Joint `j`'s mimic coupling: an existing, other, non-mimic master; finite numbers.
    fn mimic(&self, joints: &[Joint], j: usize) -> Result<(), String> {
        let Some(m) = joints[j].mimic else {
            return Ok(());
        };
        if m.joint >= joints.len() || m.joint == j {
            return Err("mimic refers to a joint that does not exist".into());
        }
        if joints[m.joint].mimic.is_some() {
            return Err(format!(
                "mimics '{}', which is itself a mimic joint",
                joints[m.joint].name
            ));
        }
        if !(m.multiplier.is_finite() && m.offset.is_finite()) {
            return Err("mimic multiplier and offset must be finite".into());
        }
        Ok(())
    }

    /// Every non-root link hangs from the root (this also rules out cycles).
    pub fn tree(
        &self,
        links: &[Link],
        joints: &[Joint],
        parent_joint: &[Option<usize>],
    ) -> Result<(), GripperError> {
        for (l, link) in links.iter().enumerate().skip(1) {
            let el = || format!("link '{}'", link.name);
            let mut cur = l;
            let mut steps = 0;
            while let Some(j) = parent_joint[cur] {
                cur = joints[j].parent;
                steps += 1;
                if steps > links.len() {
                    return Err(self.err(el(), "the joints form a cycle"));
                }
            }
            if cur != 0 {
                return Err(self.err(
                    el(),
                    format!("not connected to the root link '{}'", links[0].name),
                ));
            }
        }
        Ok(())
    }

    /// The eigengrasps fit the joints (one entry each, one bound per eigengrasp); given in
    /// the caller's joint order, they are permuted to follow the sort `order` (new → old).
    pub fn eigengrasps(
        &self,
        e: Eigengrasps,
        order: &[usize],
    ) -> Result<Eigengrasps, GripperError> {
        let dof = order.len();
        if e.mean.len() != dof || e.basis.iter().any(|b| b.len() != dof) {
            return Err(self.err(
                "eigengrasps",
                format!("mean and every basis vector need {dof} entries (one per joint)"),
            ));
        }
        if e.bounds.len() != e.basis.len() {
            return Err(self.err("eigengrasps", "one amplitude bound per eigengrasp"));
        }
        let permute = |v: &[f64]| -> Vec<f64> { order.iter().map(|&old| v[old]).collect() };
        Ok(Eigengrasps {
            mean: permute(&e.mean),
            basis: e.basis.iter().map(|b| permute(b)).collect(),
            bounds: e.bounds,
        })
    }

    /// Every virtual contact is on an existing link.
    pub fn contact_sets(&self, sets: &[ContactSet], links: usize) -> Result<(), GripperError> {
        for set in sets {
            if let Some(c) = set.contacts.iter().find(|c| c.link >= links) {
                return Err(self.err(
                    format!("contact set '{}'", set.name),
                    format!("link index {} does not exist", c.link),
                ));
            }
        }
        Ok(())
    }
}

/// The joints sorted parent-first (by the depth of their child link), mimic indices
/// remapped; and the sort as `order[new] = old`.
pub(crate) fn parent_first(
    joints: Vec<Joint>,
    parent_joint: &[Option<usize>],
) -> (Vec<Joint>, Vec<usize>) {
    let depth = |l: usize| {
        let mut d = 0;
        let mut cur = l;
        while let Some(j) = parent_joint[cur] {
            cur = joints[j].parent;
            d += 1;
        }
        d
    };
    let mut order: Vec<usize> = (0..joints.len()).collect();
    order.sort_by_key(|&j| depth(joints[j].child));
    let mut new_index = vec![0; joints.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old] = new;
    }
    let mut sorted: Vec<Joint> = order.iter().map(|&j| joints[j].clone()).collect();
    for joint in &mut sorted {
        if let Some(m) = &mut joint.mimic {
            m.joint = new_index[m.joint];
        }
    }
    (sorted, order)
}
