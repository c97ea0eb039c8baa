//! Motion primitives as belt patterns, and the map between belt speeds and the held
//! object's twist.
//!
//! A belt touching the object at `p_G` and driving along the unit `d_G` (both in G) moves
//! the object's material point there along `d_G` at the belt's speed when it does not
//! slip. For an object twist (v, ω) about G's origin that is
//!
//! `s = d_G · (v + ω × p_G) = d_G · v + (p_G × d_G) · ω`,
//!
//! one row per belt. The belts run along the fingers (≈ z), so they set only v_z, ω_x and
//! ω_y; the jaws and friction hold the other three. With the belts at x = ±b on fingers
//! at y = ±w/2 this gives the thesis's patterns: translation s = v for every belt, pitch
//! s = ±ω w/2 by finger, roll s = ∓ω b by side.

use graspkit_spatial::Vec3;
use serde::{Deserialize, Serialize};

/// A belt primitive: which of the three controllable directions it moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Primitive {
    /// Along z of G, metres (the thesis's Z-translation).
    Translate,
    /// About x of G, radians (the thesis's pitch).
    Pitch,
    /// About y of G, the closing axis, radians (the thesis's roll).
    Roll,
}

impl Primitive {
    pub const ALL: [Primitive; 3] = [Primitive::Translate, Primitive::Pitch, Primitive::Roll];

    /// The twist of this primitive at unit rate (1 m/s or 1 rad/s).
    pub fn unit(self) -> InHandTwist {
        match self {
            Primitive::Translate => InHandTwist::new(1.0, 0.0, 0.0),
            Primitive::Pitch => InHandTwist::new(0.0, 1.0, 0.0),
            Primitive::Roll => InHandTwist::new(0.0, 0.0, 1.0),
        }
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Primitive::Translate => "translate",
            Primitive::Pitch => "pitch",
            Primitive::Roll => "roll",
        }
    }

    /// The unit of its amount: "m" or "rad".
    pub fn unit_name(self) -> &'static str {
        match self {
            Primitive::Translate => "m",
            _ => "rad",
        }
    }
}

/// The object's twist in the three directions belts control, in G about G's origin:
/// `vz` m/s along z, `wx` and `wy` rad/s about x and y.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct InHandTwist {
    pub vz: f64,
    pub wx: f64,
    pub wy: f64,
}

impl InHandTwist {
    pub fn new(vz: f64, wx: f64, wy: f64) -> InHandTwist {
        InHandTwist { vz, wx, wy }
    }

    pub fn scaled(self, k: f64) -> InHandTwist {
        InHandTwist::new(self.vz * k, self.wx * k, self.wy * k)
    }

    fn as_vec(self) -> Vec3 {
        Vec3::new(self.vz, self.wx, self.wy)
    }
}

/// Where a belt touches the object and which way it drives, in G.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeltContact {
    /// The contact point, metres in G.
    pub p_G: Vec3,
    /// The belt's drive direction (positive speed), unit, in G.
    pub drive_G: Vec3,
}

impl BeltContact {
    /// The belt's row of the map: its speed per unit (v_z, ω_x, ω_y).
    fn row(&self) -> Vec3 {
        let m = self.p_G.cross(self.drive_G);
        Vec3::new(self.drive_G.z, m.x, m.y)
    }
}

/// The belt speeds (m/s, one per contact) that move the object with `twist` when no belt
/// slips.
pub fn belt_speeds(contacts: &[BeltContact], twist: InHandTwist) -> Vec<f64> {
    let t = twist.as_vec();
    contacts.iter().map(|c| c.row().dot(t)).collect()
}

/// The object twist that belt `speeds` produce: the least-squares solution of the
/// no-slip rows (exact when the belts agree, as every primitive's pattern does). None
/// when the contacts do not determine all three directions (fewer than three belts
/// touching, or belts on one line).
pub fn twist_of(contacts: &[BeltContact], speeds: &[f64]) -> Option<InHandTwist> {
    // Normal equations of a 3-unknown least-squares problem: a 3×3 solve is all it
    // needs, so no general linear-algebra crate.
    let mut ata = graspkit_spatial::Mat3::ZERO;
    let mut atb = Vec3::ZERO;
    for (c, &s) in contacts.iter().zip(speeds) {
        let r = c.row();
        ata += graspkit_spatial::Mat3::from_cols(r * r.x, r * r.y, r * r.z);
        atb += r * s;
    }
    let scale = ata.x_axis.x + ata.y_axis.y + ata.z_axis.z;
    if scale.is_nan() || scale <= 0.0 || ata.determinant().abs() < 1e-12 * scale.powi(3) {
        return None;
    }
    let x = ata.inverse() * atb;
    Some(InHandTwist::new(x.x, x.y, x.z))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Four belts at x = ±b on fingers at y = ±h, touching at height z, driving along +z.
    fn square(b: f64, h: f64, z: f64) -> Vec<BeltContact> {
        let mut v = Vec::new();
        for y in [h, -h] {
            for x in [-b, b] {
                v.push(BeltContact {
                    p_G: Vec3::new(x, y, z),
                    drive_G: Vec3::Z,
                });
            }
        }
        v
    }

    #[test]
    fn the_thesis_patterns_come_out_of_the_geometry() {
        let c = square(0.0095, 0.025, 0.0);
        // Translation: every belt the same way at the object's speed.
        assert_eq!(belt_speeds(&c, Primitive::Translate.unit()), vec![1.0; 4]);
        // Pitch: one finger against the other, at ω times the half-width.
        let p = belt_speeds(&c, Primitive::Pitch.unit());
        assert_eq!(p, vec![0.025, 0.025, -0.025, -0.025]);
        // Roll: each finger's belts against each other, the same on both fingers in G.
        let r = belt_speeds(&c, Primitive::Roll.unit());
        assert_eq!(r, vec![0.0095, -0.0095, 0.0095, -0.0095]);
    }

    #[test]
    fn two_belts_on_one_line_do_not_determine_the_twist() {
        let c = square(0.0095, 0.025, 0.0);
        assert!(twist_of(&c[..2], &[1.0, 1.0]).is_none());
        assert!(twist_of(&[], &[]).is_none());
    }

    proptest! {
        /// The forward map inverts the inverse one for any belt layout that determines
        /// the twist (tilted drives, offset contacts, any twist).
        #[test]
        fn twist_of_inverts_belt_speeds(
            b in 0.003f64..0.02, h in 0.005f64..0.06, z in -0.02f64..0.02,
            tilt in -0.2f64..0.2, vz in -0.05f64..0.05, wx in -2.0f64..2.0, wy in -2.0f64..2.0,
        ) {
            let mut c = square(b, h, z);
            for k in &mut c {
                let s = if k.p_G.y > 0.0 { 1.0 } else { -1.0 };
                k.drive_G = Vec3::new(0.0, s * tilt.sin(), tilt.cos());
            }
            let t = InHandTwist::new(vz, wx, wy);
            let back = twist_of(&c, &belt_speeds(&c, t)).unwrap();
            prop_assert!((back.vz - vz).abs() < 1e-9);
            prop_assert!((back.wx - wx).abs() < 1e-7);
            prop_assert!((back.wy - wy).abs() < 1e-7);
        }
    }
}
