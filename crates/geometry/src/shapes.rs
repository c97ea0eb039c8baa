//! Parametric closed meshes for tests and examples, all in metres, outward-oriented.
//!
//! Every round shape is a surface of revolution of a profile about +z ([`revolve`]);
//! [`cuboid`] is separate. Shapes are centred at the origin except [`bottle`], which
//! stands on z = 0 like an object on a table.

use crate::mesh::Mesh;
use graspkit_spatial::Vec3;
use std::f64::consts::PI;

/// A box with edge lengths `size` (x, y, z), centred at the origin: 8 vertices, 12 triangles.
pub fn cuboid(size: Vec3) -> Mesh {
    let h = 0.5 * size;
    let v: Vec<Vec3> = (0..8)
        .map(|i| {
            Vec3::new(
                if i & 1 == 0 { -h.x } else { h.x },
                if i & 2 == 0 { -h.y } else { h.y },
                if i & 4 == 0 { -h.z } else { h.z },
            )
        })
        .collect();
    // Two triangles per face, counter-clockwise seen from outside.
    let t = vec![
        [0, 2, 1],
        [1, 2, 3], // -z
        [4, 5, 6],
        [5, 7, 6], // +z
        [0, 1, 4],
        [1, 5, 4], // -y
        [2, 6, 3],
        [3, 6, 7], // +y
        [0, 4, 2],
        [2, 4, 6], // -x
        [1, 3, 5],
        [3, 7, 5], // +x
    ];
    Mesh::new("box", v, t).expect("a valid box")
}

/// Revolves a profile of `(radius, z)` points about the z axis with `segments` vertices per
/// ring. The profile runs from a point on the axis (radius 0) at the bottom to one at the
/// top, with the solid on the axis side; interior points must have radius > 0. The result
/// is closed and outward-oriented.
///
/// # Panics
/// If the profile does not start and end on the axis, has an interior point on the axis,
/// has fewer than 3 points, or `segments < 3` (programming errors: the CLI validates its
/// flags before calling).
pub fn revolve(name: &str, profile: &[(f64, f64)], segments: usize) -> Mesh {
    assert!(segments >= 3, "revolve needs at least 3 segments");
    assert!(
        profile.len() >= 3,
        "revolve needs at least 3 profile points"
    );
    let last = profile.len() - 1;
    assert!(
        profile[0].0 == 0.0 && profile[last].0 == 0.0,
        "profile must start and end on the axis"
    );
    assert!(
        profile[1..last].iter().all(|p| p.0 > 0.0),
        "interior profile points need radius > 0"
    );
    let mut vertices = vec![Vec3::new(0.0, 0.0, profile[0].1)];
    for &(r, z) in &profile[1..last] {
        for j in 0..segments {
            let a = 2.0 * PI * j as f64 / segments as f64;
            vertices.push(Vec3::new(r * a.cos(), r * a.sin(), z));
        }
    }
    let top = vertices.len() as u32;
    vertices.push(Vec3::new(0.0, 0.0, profile[last].1));
    let n = segments as u32;
    let ring = |i: usize, j: u32| 1 + (i as u32) * n + (j % n);
    let rings = last - 1;
    let mut triangles = Vec::with_capacity(2 * segments * rings);
    for j in 0..n {
        triangles.push([0, ring(0, j + 1), ring(0, j)]);
    }
    for i in 0..rings - 1 {
        for j in 0..n {
            triangles.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
            triangles.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
        }
    }
    for j in 0..n {
        triangles.push([ring(rings - 1, j), ring(rings - 1, j + 1), top]);
    }
    Mesh::new(name, vertices, triangles).expect("a valid surface of revolution")
}

/// A UV sphere of radius `r` (metres) with `segments` around and `rings` from pole to pole.
pub fn sphere(r: f64, segments: usize, rings: usize) -> Mesh {
    let rings = rings.max(2);
    let profile: Vec<(f64, f64)> = (0..=rings)
        .map(|k| {
            let phi = PI * k as f64 / rings as f64;
            let rad = if k == 0 || k == rings {
                0.0
            } else {
                r * phi.sin()
            };
            (rad, -r * phi.cos())
        })
        .collect();
    revolve("sphere", &profile, segments)
}

/// A cylinder of radius `r` and height `h` along z, centred at the origin. Its cross-section
/// is the regular `segments`-gon inscribed in the circle.
pub fn cylinder(r: f64, h: f64, segments: usize) -> Mesh {
    revolve(
        "cylinder",
        &[(0.0, -0.5 * h), (r, -0.5 * h), (r, 0.5 * h), (0.0, 0.5 * h)],
        segments,
    )
}

/// A cylinder of radius `r` and height `h` along z from z = 0, its rims rounded by
/// quarter circles of radius `fillet` in `steps` facets each (the BOP thesis's
/// lower-curvature object, Fig. 3-6). `fillet` must be below `r` and `h / 2`.
pub fn rounded_cylinder(r: f64, h: f64, fillet: f64, steps: usize, segments: usize) -> Mesh {
    let arc = |k: usize| std::f64::consts::FRAC_PI_2 * k as f64 / steps as f64;
    let f = fillet;
    let mut profile = vec![(0.0, 0.0)];
    profile.extend((0..=steps).map(|k| (r - f + f * arc(k).sin(), f - f * arc(k).cos())));
    profile.extend((0..=steps).map(|k| (r - f + f * arc(k).cos(), h - f + f * arc(k).sin())));
    profile.push((0.0, h));
    revolve("rounded cylinder", &profile, segments)
}

/// A cylinder of radius `r` and height `h` along z from z = 0 with a groove `depth` deep
/// all round between heights `z0` and `z1` (the BOP thesis's indented cylinder, Fig. 3-7).
pub fn grooved_cylinder(r: f64, h: f64, z0: f64, z1: f64, depth: f64, segments: usize) -> Mesh {
    let profile = [
        (0.0, 0.0),
        (r, 0.0),
        (r, z0),
        (r - depth, z0),
        (r - depth, z1),
        (r, z1),
        (r, h),
        (0.0, h),
    ];
    revolve("grooved cylinder", &profile, segments)
}

/// A capsule along z: a cylinder of radius `r` whose flat ends, `length` apart, are capped
/// by hemispheres (total height `length + 2 r`). `rings` per hemisphere.
pub fn capsule(r: f64, length: f64, segments: usize, rings: usize) -> Mesh {
    let rings = rings.max(1);
    let mut profile = vec![(0.0, -0.5 * length - r)];
    for k in 1..=rings {
        let phi = 0.5 * PI * k as f64 / rings as f64;
        profile.push((r * phi.sin(), -0.5 * length - r * phi.cos()));
    }
    for k in 0..rings {
        let phi = 0.5 * PI * k as f64 / rings as f64;
        profile.push((r * phi.cos(), 0.5 * length + r * phi.sin()));
    }
    profile.push((0.0, 0.5 * length + r));
    revolve("capsule", &profile, segments)
}

/// A thin curved object like a banana: a prolate spheroid `length` long (its axis measured
/// along the arc) and `2 r` thick, its axis bent onto a circular arc of `bend` radians in the
/// x–z plane, the arc's midpoint at the origin, tangent to x there and curving up (+z)
/// towards both ends. `rings` from tip to tip. The bend keeps every cross-section a disc
/// centred on the arc and normal to it, so the volume is the straight spheroid's,
/// (4/3) π r² (length / 2) (Pappus); it needs `r < length / bend`, the arc's radius.
///
/// # Panics
/// If `bend` is not in (0, 2π) or `r` is not below the arc's radius (a programming error:
/// the CLI checks).
pub fn banana(r: f64, length: f64, bend: f64, segments: usize, rings: usize) -> Mesh {
    assert!(bend > 0.0 && bend < 2.0 * PI, "bend must be in (0, 2π)");
    let radius = length / bend;
    assert!(r < radius, "the bend folds the object onto itself");
    let rings = rings.max(2);
    let profile: Vec<(f64, f64)> = (0..=rings)
        .map(|k| {
            let t = PI * k as f64 / rings as f64;
            let z = -0.5 * length * t.cos();
            (
                if k == 0 || k == rings {
                    0.0
                } else {
                    r * t.sin()
                },
                z,
            )
        })
        .collect();
    let straight = revolve("banana", &profile, segments);
    // z (arc length from the midpoint) → angle φ on the arc; the section's x and y go to
    // the arc's normal n = (−sin φ, 0, cos φ) and to −y, so that (n, −y, tangent) is
    // right-handed like (x, y, z) and the surface stays outward.
    let vertices: Vec<Vec3> = straight
        .vertices()
        .iter()
        .map(|v| {
            let phi = v.z / radius;
            let (s, c) = phi.sin_cos();
            let centre = Vec3::new(radius * s, 0.0, radius * (1.0 - c));
            centre + Vec3::new(-s, 0.0, c) * v.x - Vec3::Y * v.y
        })
        .collect();
    Mesh::new("banana", vertices, straight.triangles().to_vec()).expect("a valid bent spheroid")
}

/// A cup (a mug without its handle) standing on z = 0: outer radius `r`, height `h`,
/// wall and base `wall` thick, open at the top (metres). Closed and outward-oriented: the
/// solid is the wall, so the inside of the cup is outside the mesh.
///
/// # Panics
/// If `wall` is not smaller than `r` and `h` (a programming error: the CLI checks).
pub fn cup(r: f64, h: f64, wall: f64, segments: usize) -> Mesh {
    assert!(
        wall > 0.0 && wall < r && wall < h,
        "the wall must be thinner than the cup"
    );
    revolve(
        "cup",
        &[
            (0.0, 0.0),
            (r, 0.0),
            (r, h),
            (r - wall, h),
            (r - wall, wall),
            (0.0, wall),
        ],
        segments,
    )
}

/// Dimensions of [`bottle`], metres.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BottleSize {
    pub body_radius: f64,
    pub body_height: f64,
    /// Height over which the radius narrows from body to neck (a smooth cosine blend).
    pub shoulder_height: f64,
    pub neck_radius: f64,
    pub neck_height: f64,
}

impl Default for BottleSize {
    /// A 0.5 l drinks bottle: 70 mm across, 230 mm tall, 26 mm neck.
    fn default() -> Self {
        BottleSize {
            body_radius: 0.035,
            body_height: 0.15,
            shoulder_height: 0.04,
            neck_radius: 0.013,
            neck_height: 0.04,
        }
    }
}

/// A bottle standing on z = 0: a cylindrical body, a shoulder narrowing to the neck, and a
/// cylindrical neck with a flat top.
pub fn bottle(size: BottleSize, segments: usize, shoulder_rings: usize) -> Mesh {
    let BottleSize {
        body_radius: rb,
        body_height: hb,
        shoulder_height: hs,
        neck_radius: rn,
        neck_height: hn,
    } = size;
    let mut profile = vec![(0.0, 0.0), (rb, 0.0), (rb, hb)];
    let k_max = shoulder_rings.max(1);
    for k in 1..=k_max {
        let s = k as f64 / k_max as f64;
        profile.push((rn + (rb - rn) * 0.5 * (1.0 + (PI * s).cos()), hb + s * hs));
    }
    profile.push((rn, hb + hs + hn));
    profile.push((0.0, hb + hs + hn));
    revolve("bottle", &profile, segments)
}
