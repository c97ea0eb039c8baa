//! The everyday objects of the modular-grasping paper's simulations: the ketchup bottle of
//! its Table I and the phone, book, flask, cup, glass and aircraft model of its Table II and
//! Fig. 5. The paper publishes neither the meshes nor their sizes; these are the common
//! sizes of such objects, stated on each variant, so that a design run on them can be set
//! beside the paper's.
//!
//! Every object rests on z = 0 and is centred in x and y; metres. All are closed and
//! outward-oriented.

use crate::mesh::Mesh;
use crate::parts::prism;
use crate::shapes::{self, BottleSize, revolve};
use graspkit_spatial::{Pose, Vec3};

/// One of the paper's objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Household {
    /// A ketchup bottle 60 mm across and 200 mm tall: a 130 mm body, a 30 mm shoulder and a
    /// 40 mm neck 24 mm across (Table I).
    Ketchup,
    /// A smartphone, 71 × 146 × 7.8 mm.
    Phone,
    /// A hardback book, 150 × 220 × 30 mm.
    Book,
    /// A 250 ml Erlenmeyer flask: 80 mm across the base, a cone to a 34 mm neck at 90 mm,
    /// 140 mm tall (solid: the opening is not modelled).
    Flask,
    /// A cup without its handle, 80 mm across, 100 mm tall, 5 mm wall, open at the top
    /// (`mesh make cup` with its defaults).
    Cup,
    /// A tumbler glass, 60 mm across the base and 72 mm at the rim, 120 mm tall, 3 mm
    /// wall, open at the top.
    Glass,
    /// A flat aircraft model cut from 30 mm board: a 300 mm fuselage 40 mm wide, swept
    /// wings of 300 mm span, a 120 mm tailplane (the planform only: no fin, one thickness).
    Aircraft,
}

impl Household {
    /// Table I's object first, then Table II's in the paper's order.
    pub const ALL: [Household; 7] = [
        Household::Ketchup,
        Household::Phone,
        Household::Book,
        Household::Flask,
        Household::Cup,
        Household::Glass,
        Household::Aircraft,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Household::Ketchup => "ketchup",
            Household::Phone => "phone",
            Household::Book => "book",
            Household::Flask => "flask",
            Household::Cup => "cup",
            Household::Glass => "glass",
            Household::Aircraft => "aircraft",
        }
    }

    /// The object called `name`, if it is one.
    pub fn from_name(name: &str) -> Option<Household> {
        Household::ALL.into_iter().find(|h| h.name() == name)
    }

    /// The object's mesh in metres, resting on z = 0.
    pub fn mesh(self) -> Mesh {
        match self {
            Household::Ketchup => shapes::bottle(
                BottleSize {
                    body_radius: 0.03,
                    body_height: 0.13,
                    shoulder_height: 0.03,
                    neck_radius: 0.012,
                    neck_height: 0.04,
                },
                64,
                16,
            ),
            Household::Phone => standing_box(Vec3::new(0.071, 0.146, 0.0078)),
            Household::Book => standing_box(Vec3::new(0.15, 0.22, 0.03)),
            Household::Flask => revolve(
                "flask",
                &[
                    (0.0, 0.0),
                    (0.04, 0.0),
                    (0.04, 0.008),
                    (0.017, 0.09),
                    (0.017, 0.14),
                    (0.0, 0.14),
                ],
                64,
            ),
            Household::Cup => shapes::cup(0.04, 0.1, 0.005, 64),
            Household::Glass => revolve(
                "glass",
                &[
                    (0.0, 0.0),
                    (0.03, 0.0),
                    (0.036, 0.12),
                    (0.033, 0.12),
                    (0.027, 0.004),
                    (0.0, 0.004),
                ],
                64,
            ),
            Household::Aircraft => aircraft(),
        }
    }
}

/// A box of edge lengths `size` standing on z = 0.
fn standing_box(size: Vec3) -> Mesh {
    shapes::cuboid(size).transformed(&Pose::from_translation(Vec3::new(0.0, 0.0, 0.5 * size.z)))
}

/// The aircraft's planform (x forward, y to port), swept up to 30 mm.
fn aircraft() -> Mesh {
    let w = 0.02;
    let outline = [
        [0.15, 0.0],
        [0.12, w],
        [0.03, w],
        [-0.01, 0.15],
        [-0.04, 0.15],
        [-0.03, w],
        [-0.11, w],
        [-0.135, 0.06],
        [-0.15, 0.06],
        [-0.15, -0.06],
        [-0.135, -0.06],
        [-0.11, -w],
        [-0.03, -w],
        [-0.04, -0.15],
        [-0.01, -0.15],
        [0.03, -w],
        [0.12, -w],
    ];
    // The outline is a fixed simple polygon: triangulating it cannot fail.
    prism("aircraft", &outline, &[], 0.03).expect("the aircraft outline is a simple polygon")
}
