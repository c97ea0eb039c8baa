//! Industrial test parts for the synthesis table (the pipeline paper's Table 1, Fig. 10):
//! sheet-metal brackets and machined parts, built as prisms of 2-D profiles ([`prism`]) and
//! surfaces of revolution. The paper's CAD models are not published; these are parts of the
//! same kinds and sizes a bin-picking cell sees (40–120 mm, 4–6 mm stock), each named after
//! the shape it has and mapped to the paper's column it stands in for
//! ([`Part::paper_name`]).
//!
//! Every part rests on z = 0 and is centred in x and y; metres.

use crate::error::MeshError;
use crate::mesh::Mesh;
use crate::shapes::revolve;
use graspkit_spatial::Vec3;
use std::f64::consts::TAU;

/// A point of a 2-D profile, metres.
pub type Point2 = [f64; 2];

/// Twice the signed area of a closed polygon (positive when counter-clockwise).
fn twice_area(ring: &[Point2]) -> f64 {
    (0..ring.len())
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// `ring` turned counter-clockwise (`ccw`) or clockwise.
fn oriented(ring: &[Point2], ccw: bool) -> Vec<Point2> {
    let mut r = ring.to_vec();
    if (twice_area(&r) > 0.0) != ccw {
        r.reverse();
    }
    r
}

/// The area of a profile with holes, m².
pub fn profile_area(outline: &[Point2], holes: &[Vec<Point2>]) -> f64 {
    0.5 * (twice_area(outline).abs() - holes.iter().map(|h| twice_area(h).abs()).sum::<f64>())
}

/// A closed, outward-oriented prism: the polygon `outline` (any orientation, no repeated
/// closing point) minus `holes`, in the xy plane, swept from z = 0 to z = `height`. The caps
/// are triangulated by ear clipping (the `earcut` crate, a port of Mapbox's earcut).
pub fn prism(
    name: &str,
    outline: &[Point2],
    holes: &[Vec<Point2>],
    height: f64,
) -> Result<Mesh, MeshError> {
    let mut rings = vec![oriented(outline, true)];
    rings.extend(holes.iter().map(|h| oriented(h, false)));
    let flat: Vec<Point2> = rings.concat();
    let mut starts = Vec::new();
    let mut at = 0u32;
    for r in &rings {
        starts.push(at);
        at += r.len() as u32;
    }
    let mut caps: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(flat.iter().copied(), &starts[1..], &mut caps);
    let n = flat.len() as u32;
    let mut vertices: Vec<Vec3> = flat.iter().map(|p| Vec3::new(p[0], p[1], 0.0)).collect();
    vertices.extend(flat.iter().map(|p| Vec3::new(p[0], p[1], height)));
    let mut triangles = Vec::with_capacity(caps.len() * 2 / 3 + 2 * flat.len());
    for t in caps.chunks_exact(3) {
        let (a, mut b, mut c) = (t[0], t[1], t[2]);
        let tri = [flat[a as usize], flat[b as usize], flat[c as usize]];
        if twice_area(&tri) < 0.0 {
            (b, c) = (c, b);
        }
        triangles.push([n + a, n + b, n + c]);
        triangles.push([a, c, b]);
    }
    // Walls: the solid lies left of every ring's direction (outline counter-clockwise,
    // holes clockwise), so (bottom i, bottom j, top j) faces outward.
    for (r, &s) in rings.iter().zip(&starts) {
        let len = r.len() as u32;
        for k in 0..len {
            let (i, j) = (s + k, s + (k + 1) % len);
            triangles.push([i, j, n + j]);
            triangles.push([i, n + j, n + i]);
        }
    }
    Mesh::new(name, vertices, triangles)
}

/// A profile in the xz plane (x across, z up) swept `width` along y, centred on y = 0.
fn swept_profile(name: &str, profile: &[Point2], width: f64) -> Mesh {
    let flat = prism(name, profile, &[], width).expect("a valid profile");
    // (u, v, s) → (u, w/2 − s, v): a rotation about x, so the orientation is kept.
    let vertices = flat
        .vertices()
        .iter()
        .map(|p| Vec3::new(p.x, 0.5 * width - p.z, p.y))
        .collect();
    Mesh::new(name, vertices, flat.triangles().to_vec()).expect("a rotated prism")
}

/// `n` points on a circle, counter-clockwise.
fn circle(center: Point2, r: f64, n: usize) -> Vec<Point2> {
    (0..n)
        .map(|k| {
            let a = TAU * k as f64 / n as f64;
            [center[0] + r * a.cos(), center[1] + r * a.sin()]
        })
        .collect()
}

/// The six test parts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Part {
    /// An L-bracket: legs 60 and 50 mm, 4 mm stock, 40 mm wide.
    LBracket,
    /// A Z-bracket: 50 mm web, 30 mm flanges each way, 4 mm stock, 40 mm wide.
    ZBracket,
    /// A U-bracket (channel): 60 mm base, 40 mm sides, 4 mm stock, 40 mm wide.
    UBracket,
    /// A flat plate 100 × 60 × 5 mm with four 10 mm holes and a 20 mm one in the middle.
    HoledPlate,
    /// A 120 × 50 × 6 mm plate with seven 8 × 8 mm lumps on three of its sides.
    MultiSideBracket,
    /// A cylinder (30 mm across, 70 mm tall) on a flange (70 mm across, 8 mm thick).
    FlangedCylinder,
}

/// Sheet thickness of the bent brackets, metres.
const STOCK: f64 = 0.004;

impl Part {
    /// In the order of the paper's Table 1 columns they stand in for.
    pub const ALL: [Part; 6] = [
        Part::LBracket,
        Part::ZBracket,
        Part::UBracket,
        Part::HoledPlate,
        Part::MultiSideBracket,
        Part::FlangedCylinder,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Part::LBracket => "l-bracket",
            Part::ZBracket => "z-bracket",
            Part::UBracket => "u-bracket",
            Part::HoledPlate => "holed-plate",
            Part::MultiSideBracket => "multi-side-bracket",
            Part::FlangedCylinder => "flanged-cylinder",
        }
    }

    /// The Table 1 column (pipeline paper, Fig. 10) this part stands in for.
    pub fn paper_name(self) -> &'static str {
        match self {
            Part::LBracket => "bracket",
            Part::ZBracket => "single-side bracket",
            Part::UBracket => "double-side bracket",
            Part::HoledPlate => "support bracket",
            Part::MultiSideBracket => "multi-side bracket",
            Part::FlangedCylinder => "reinforced bracket",
        }
    }

    /// The part's closed, outward-oriented mesh, resting on z = 0.
    pub fn mesh(self) -> Mesh {
        let t = STOCK;
        match self {
            Part::LBracket => swept_profile(
                self.name(),
                &centred(&[
                    [0.0, 0.0],
                    [0.06, 0.0],
                    [0.06, t],
                    [t, t],
                    [t, 0.05],
                    [0.0, 0.05],
                ]),
                0.04,
            ),
            Part::ZBracket => {
                let (f, h, s) = (0.03, 0.05, 0.5 * t);
                let profile = [
                    [-f, 0.0],
                    [s, 0.0],
                    [s, h - t],
                    [f, h - t],
                    [f, h],
                    [-s, h],
                    [-s, t],
                    [-f, t],
                ];
                swept_profile(self.name(), &profile, 0.04)
            }
            Part::UBracket => {
                let (b, h) = (0.03, 0.04);
                let profile = [
                    [-b, 0.0],
                    [b, 0.0],
                    [b, h],
                    [b - t, h],
                    [b - t, t],
                    [-b + t, t],
                    [-b + t, h],
                    [-b, h],
                ];
                swept_profile(self.name(), &profile, 0.04)
            }
            Part::HoledPlate => {
                let outline = rectangle(0.1, 0.06);
                let mut holes: Vec<_> = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]
                    .iter()
                    .map(|s| circle([0.035 * s[0], 0.018 * s[1]], 0.005, 32))
                    .collect();
                holes.push(circle([0.0, 0.0], 0.01, 48));
                prism(self.name(), &outline, &holes, 0.005).expect("a valid plate")
            }
            Part::MultiSideBracket => prism(self.name(), &centred(&lumped_outline()), &[], 0.006)
                .expect("a valid bracket"),
            Part::FlangedCylinder => revolve(
                self.name(),
                &[
                    (0.0, 0.0),
                    (0.035, 0.0),
                    (0.035, 0.008),
                    (0.015, 0.008),
                    (0.015, 0.07),
                    (0.0, 0.07),
                ],
                64,
            ),
        }
    }

    /// The part called `name` ([`Part::name`]).
    pub fn parse(name: &str) -> Option<Part> {
        Part::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// `profile` shifted so that its x extent is centred on 0.
fn centred(profile: &[Point2]) -> Vec<Point2> {
    let lo = profile.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let hi = profile
        .iter()
        .map(|p| p[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let mid = 0.5 * (lo + hi);
    profile.iter().map(|p| [p[0] - mid, p[1]]).collect()
}

/// A `w` × `h` rectangle centred on the origin, counter-clockwise.
fn rectangle(w: f64, h: f64) -> Vec<Point2> {
    let (x, y) = (0.5 * w, 0.5 * h);
    vec![[-x, -y], [x, -y], [x, y], [-x, y]]
}

/// The multi-side bracket's outline: a 120 × 50 mm plate with 8 × 8 mm lumps, three on each
/// long side and one on the +x end (seven, as the paper's part has).
fn lumped_outline() -> Vec<Point2> {
    let (x, y, l) = (0.06, 0.025, 0.008);
    let tabs = [-0.04, 0.0, 0.04];
    let mut out = vec![[-x, -y]];
    // Bottom side, left to right, lumps pointing to −y.
    for c in tabs {
        out.extend([
            [c - l / 2.0, -y],
            [c - l / 2.0, -y - l],
            [c + l / 2.0, -y - l],
            [c + l / 2.0, -y],
        ]);
    }
    out.extend([
        [x, -y],
        [x, -l / 2.0],
        [x + l, -l / 2.0],
        [x + l, l / 2.0],
        [x, l / 2.0],
        [x, y],
    ]);
    // Top side, right to left, lumps pointing to +y.
    for c in tabs.iter().rev() {
        out.extend([
            [c + l / 2.0, y],
            [c + l / 2.0, y + l],
            [c - l / 2.0, y + l],
            [c - l / 2.0, y],
        ]);
    }
    out.push([-x, y]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mass::mass_properties;
    use crate::validate::validate;

    /// Closed, consistently oriented, outward (positive volume) and of the expected volume.
    fn check_solid(m: &Mesh, volume: f64) {
        let r = validate(m);
        assert!(
            r.watertight && r.orientation_consistent,
            "{}: {r:?}",
            m.name()
        );
        assert_eq!(r.degenerate_triangles, 0, "{}", m.name());
        let mp = mass_properties(m, &r, 1000.0, &mut Vec::new());
        assert!(
            (mp.volume - volume).abs() < 1e-9 * volume.max(1e-12) + 1e-12,
            "{}: volume {} expected {volume}",
            m.name(),
            mp.volume
        );
        assert!(r.bbox_min.z.abs() < 1e-12, "{} rests on z = 0", m.name());
    }

    #[test]
    fn a_square_prism_is_a_box() {
        let m = prism("sq", &rectangle(0.02, 0.03), &[], 0.04).unwrap();
        check_solid(&m, 0.02 * 0.03 * 0.04);
        assert_eq!(m.triangles().len(), 12);
    }

    #[test]
    fn holes_are_subtracted_whatever_the_rings_orientation() {
        let outline = rectangle(0.1, 0.1);
        let mut hole = rectangle(0.02, 0.02);
        hole.reverse();
        let m = prism("frame", &outline, &[hole.clone()], 0.01).unwrap();
        check_solid(&m, (0.01 - 0.0004) * 0.01);
        let cw_outline: Vec<_> = outline.iter().rev().copied().collect();
        let n = prism("frame", &cw_outline, &[hole], 0.01).unwrap();
        check_solid(&n, (0.01 - 0.0004) * 0.01);
    }

    #[test]
    fn every_part_is_a_closed_solid_of_its_profile_volume() {
        let t = STOCK;
        let expected = [
            (0.06 * t + (0.05 - t) * t) * 0.04,
            (2.0 * (0.03 - t / 2.0) * t + 0.05 * t) * 0.04,
            (0.06 * t + 2.0 * (0.04 - t) * t) * 0.04,
            profile_area(
                &rectangle(0.1, 0.06),
                &[
                    circle([0.0, 0.0], 0.005, 32),
                    circle([0.0, 0.0], 0.005, 32),
                    circle([0.0, 0.0], 0.005, 32),
                    circle([0.0, 0.0], 0.005, 32),
                    circle([0.0, 0.0], 0.01, 48),
                ],
            ) * 0.005,
            (0.12 * 0.05 + 7.0 * 0.008 * 0.008) * 0.006,
            // Revolved polygons: the 64-gon's area is (64/2)·sin(2π/64)·r².
            32.0 * (TAU / 64.0).sin() * (0.035f64.powi(2) * 0.008 + 0.015f64.powi(2) * 0.062),
        ];
        for (p, v) in Part::ALL.into_iter().zip(expected) {
            let m = p.mesh();
            check_solid(&m, v);
            assert_eq!(Part::parse(p.name()), Some(p));
            let r = validate(&m);
            let mid = 0.5 * (r.bbox_min + r.bbox_max);
            assert!(
                mid.x.abs() < 1e-9 && mid.y.abs() < 1e-9,
                "{} is centred: {mid:?}",
                p.name()
            );
        }
    }
}
