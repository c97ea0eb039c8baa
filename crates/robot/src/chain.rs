//! A serial chain from a base link B to a tip link T: fixed transforms and 1-DoF joints,
//! forward kinematics and the geometric Jacobian.

use crate::RobotError;
use crate::links::{ChainLink, LinkFrame, link_collisions};
use graspkit_spatial::Vec3;
use graspkit_spatial::{JointKind, Pose};
use std::collections::HashMap;

/// One joint of the chain: its frame J in the previous joint's moving frame (or B) at zero,
/// its unit axis in J, and limits.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainJoint {
    pub name: String,
    /// Revolute or prismatic (fixed joints are folded into `X_PJ`).
    pub kind: JointKind,
    pub X_PJ: Pose,
    pub axis: Vec3,
    pub lower: f64,
    pub upper: f64,
    /// Largest joint speed (rad/s or m/s): the URDF's `limit velocity`, the datasheet's for
    /// the UR arms; motion timing keeps every joint within it.
    pub velocity: f64,
}

/// Joint speed assumed when a URDF gives none (`velocity` absent or 0): 1 rad/s (or m/s),
/// slower than any arm graspkit ships.
pub const DEFAULT_JOINT_VELOCITY: f64 = 1.0;

/// A serial arm: joints from base to tip, then the fixed `X_LT` from the last joint's
/// moving frame to the tip frame T.
#[derive(Clone, Debug, PartialEq)]
pub struct SerialChain {
    pub name: String,
    pub base_link: String,
    pub tip_link: String,
    pub joints: Vec<ChainJoint>,
    pub X_LT: Pose,
    /// The links from base to tip with their collision geometry (URDF chains; empty for
    /// the DH-built UR arms, whose shapes `graspkit-motion` documents).
    pub links: Vec<ChainLink>,
}

impl SerialChain {
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// `X_BT`, the tip in the base frame, at joint values `q` (radians or metres).
    pub fn fk(&self, q: &[f64]) -> Pose {
        let mut X = Pose::IDENTITY;
        for (j, &v) in self.joints.iter().zip(q) {
            X = X * j.X_PJ * j.kind.motion(j.axis, v);
        }
        X * self.X_LT
    }

    /// `X_BJ_i` for every joint i: the frame that moves with joint i (its joint frame after
    /// the joint's motion), in B, at joint values `q`; then `X_BT` last (n + 1 poses).
    /// Link geometry rides on these frames.
    pub fn frames(&self, q: &[f64]) -> Vec<Pose> {
        let mut out = Vec::with_capacity(self.dof() + 1);
        self.frames_into(q, &mut out);
        out
    }

    /// [`Self::frames`] into a reused buffer (the collision checker's inner loop).
    pub fn frames_into(&self, q: &[f64], out: &mut Vec<Pose>) {
        out.clear();
        let mut X = Pose::IDENTITY;
        for (j, &v) in self.joints.iter().zip(q) {
            X = X * j.X_PJ * j.kind.motion(j.axis, v);
            out.push(X);
        }
        out.push(X * self.X_LT);
    }

    /// `X_BT` and the 6 × n geometric Jacobian in B: rows 0–2 the tip's linear velocity,
    /// rows 3–5 its angular velocity, per unit joint rate.
    pub fn fk_and_jacobian(&self, q: &[f64]) -> (Pose, nalgebra::DMatrix<f64>) {
        let n = self.dof();
        let mut X = Pose::IDENTITY;
        let mut axes = Vec::with_capacity(n);
        for (j, &v) in self.joints.iter().zip(q) {
            X *= j.X_PJ;
            axes.push((X.rotation * j.axis, X.translation, j.kind));
            X *= j.kind.motion(j.axis, v);
        }
        let X_BT = X * self.X_LT;
        let mut J = nalgebra::DMatrix::zeros(6, n);
        for (c, (z, p, kind)) in axes.into_iter().enumerate() {
            let (lin, ang) = match kind {
                JointKind::Revolute => (z.cross(X_BT.translation - p), z),
                JointKind::Prismatic => (z, Vec3::ZERO),
                // A chain folds fixed joints into the next joint's frame.
                JointKind::Fixed => (Vec3::ZERO, Vec3::ZERO),
            };
            for k in 0..3 {
                J[(k, c)] = lin[k];
                J[(3 + k, c)] = ang[k];
            }
        }
        (X_BT, J)
    }

    /// Whether `q` is within the limits shrunk by `margin` on each side.
    pub fn within_limits(&self, q: &[f64], margin: f64) -> bool {
        self.joints
            .iter()
            .zip(q)
            .all(|(j, &v)| v >= j.lower + margin && v <= j.upper - margin)
    }

    /// The chain from `base` to `tip` of a URDF (`name` appears in errors). Fixed joints
    /// fold into the transforms; continuous joints get ±π limits.
    pub fn from_urdf(
        name: &str,
        urdf: &str,
        base: &str,
        tip: &str,
    ) -> Result<SerialChain, RobotError> {
        let err = |m: String| RobotError {
            source_name: name.to_string(),
            message: m,
        };
        graspkit_files::check_xml_depth(urdf, graspkit_files::MAX_XML_DEPTH)
            .map_err(|e| err(e.to_string()))?;
        let robot = urdf_rs::read_from_string(urdf).map_err(|e| err(e.to_string()))?;
        let path = joint_path(&robot, base, tip).map_err(err)?;
        let links_by_name: HashMap<&str, &urdf_rs::Link> =
            robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
        let mut links = Vec::new();
        let mut place = |name: &str, frame: LinkFrame, X_FL: Pose| -> Result<(), RobotError> {
            let link = links_by_name[name];
            let collision = link_collisions(link, &format!("link '{name}'")).map_err(err)?;
            links.push(ChainLink {
                name: name.to_string(),
                frame,
                X_FL,
                collision,
            });
            Ok(())
        };
        place(base, LinkFrame::Base, Pose::IDENTITY)?;
        let mut joints = Vec::new();
        let mut pending = Pose::IDENTITY;
        for j in path {
            let X = urdf_pose(&j.origin);
            let at = format!("joint '{}'", j.name);
            if !links_by_name.contains_key(j.child.link.as_str()) {
                return Err(err(format!("{at}: no link '{}'", j.child.link)));
            }
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => {
                    pending *= X;
                    let frame = joints
                        .len()
                        .checked_sub(1)
                        .map_or(LinkFrame::Base, LinkFrame::Joint);
                    place(&j.child.link, frame, pending)?;
                    continue;
                }
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    JointKind::Revolute
                }
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                _ => {
                    return Err(err(format!(
                        "{at}: only revolute, continuous, prismatic and fixed joints form a serial arm"
                    )));
                }
            };
            let (lower, upper) = if j.joint_type == urdf_rs::JointType::Continuous {
                (-std::f64::consts::PI, std::f64::consts::PI)
            } else {
                (j.limit.lower, j.limit.upper)
            };
            if !(lower.is_finite() && upper.is_finite() && lower <= upper) {
                return Err(err(format!(
                    "{at}: limits [{lower}, {upper}] must be finite and ordered"
                )));
            }
            let a = Vec3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
            if !(a.is_finite() && a.length() > 1e-9) {
                return Err(err(format!(
                    "{at}: the axis must be a non-zero finite vector"
                )));
            }
            let velocity = j.limit.velocity;
            if !(velocity.is_finite() && velocity >= 0.0) {
                return Err(err(format!(
                    "{at}: the velocity limit must be a finite number >= 0, got {velocity}"
                )));
            }
            joints.push(ChainJoint {
                name: j.name.clone(),
                kind,
                X_PJ: pending * X,
                axis: a.normalize(),
                lower,
                upper,
                velocity: if velocity > 0.0 {
                    velocity
                } else {
                    DEFAULT_JOINT_VELOCITY
                },
            });
            pending = Pose::IDENTITY;
            place(
                &j.child.link,
                LinkFrame::Joint(joints.len() - 1),
                Pose::IDENTITY,
            )?;
        }
        if joints.is_empty() {
            return Err(err(format!("no moving joint between '{base}' and '{tip}'")));
        }
        Ok(SerialChain {
            name: robot.name.clone(),
            base_link: base.to_string(),
            tip_link: tip.to_string(),
            joints,
            X_LT: pending,
            links,
        })
    }
}

/// The joints from `base` down to `tip`, in that order.
fn joint_path<'a>(
    robot: &'a urdf_rs::Robot,
    base: &str,
    tip: &str,
) -> Result<Vec<&'a urdf_rs::Joint>, String> {
    let by_child: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j))
        .collect();
    if !robot.links.iter().any(|l| l.name == tip) {
        return Err(format!("no link '{tip}'"));
    }
    if !robot.links.iter().any(|l| l.name == base) {
        return Err(format!("no link '{base}'"));
    }
    // Walk from the tip up to the base.
    let mut path = Vec::new();
    let mut link = tip;
    while link != base {
        let j = by_child
            .get(link)
            .ok_or_else(|| format!("'{tip}' is not below '{base}'"))?;
        path.push(*j);
        link = j.parent.link.as_str();
        if path.len() > robot.joints.len() {
            return Err("the joints form a cycle".into());
        }
    }
    path.reverse();
    Ok(path)
}

fn urdf_pose(p: &urdf_rs::Pose) -> Pose {
    graspkit_spatial::pose_from_xyz_rpy(p.xyz.0, p.rpy.0)
}
