//! `graspkit mesh info` and `graspkit mesh make`.

use crate::error::{CliResult, emit, input, print_json};
use clap::{Args, Subcommand, ValueEnum};
use graspkit_geometry::{mass, shapes, validate, write_mesh};
use graspkit_spatial::{Vec3, Xyz};
use serde_json::json;
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum MeshCommand {
    /// Validate a mesh and report its mass properties, rho and principal axes.
    #[command(
        after_help = "Examples:\n  graspkit mesh info mug.obj\n  graspkit mesh info part.stl --scale 0.001 --json\n  graspkit mesh info scan.ply --density 700"
    )]
    Info(InfoArgs),
    /// Write a parametric object (box, sphere, cylinder, capsule, bottle, cup) as STL or OBJ.
    #[command(
        after_help = "Examples:\n  graspkit mesh make bottle -o bottle.stl\n  graspkit mesh make box --size 0.05,0.08,0.12 -o box.obj\n  graspkit mesh make cylinder --radius 0.033 --height 0.12 --segments 128 -o can.stl\n  graspkit mesh make capsule --radius 0.02 --length 0.06 -o capsule.stl"
    )]
    Make(MakeArgs),
}

#[derive(Args)]
pub struct InfoArgs {
    /// Mesh file: .stl (ASCII or binary), .obj or .ply (ASCII or binary).
    pub file: PathBuf,
    /// Multiply every coordinate by S first (e.g. 0.001 for a file in millimetres).
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    pub scale: f64,
    /// Uniform density for mass and inertia, kg/m³.
    #[arg(long, value_name = "KG_PER_M3", default_value_t = mass::DEFAULT_DENSITY)]
    pub density: f64,
    /// Print machine-readable JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Shape {
    Box,
    Sphere,
    Cylinder,
    Capsule,
    Bottle,
    /// A mug without its handle: --radius (0.04), --height (0.1), --wall (0.005).
    Cup,
}

#[derive(Args)]
pub struct MakeArgs {
    pub shape: Shape,
    /// Output file (.stl binary or .obj).
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    /// Box edge lengths X,Y,Z in metres.
    #[arg(long, value_name = "X,Y,Z", value_delimiter = ',', default_values_t = [0.05, 0.05, 0.05])]
    pub size: Vec<f64>,
    /// Radius in metres (sphere 0.03, cylinder 0.03, capsule 0.02 by default).
    #[arg(long)]
    pub radius: Option<f64>,
    /// Cylinder or cup height in metres.
    #[arg(long, default_value_t = 0.1)]
    pub height: f64,
    /// Cup wall and base thickness, metres.
    #[arg(long, default_value_t = 0.005)]
    pub wall: f64,
    /// Capsule: distance between the hemisphere centres, metres.
    #[arg(long, default_value_t = 0.08)]
    pub length: f64,
    /// Vertices around each ring of a round shape.
    #[arg(long, default_value_t = 64)]
    pub segments: usize,
    /// Rings from pole to pole (sphere), per hemisphere (capsule) or in the shoulder (bottle).
    #[arg(long, default_value_t = 32)]
    pub rings: usize,
    /// Bottle body radius, metres.
    #[arg(long, default_value_t = shapes::BottleSize::default().body_radius)]
    pub body_radius: f64,
    /// Bottle body height, metres.
    #[arg(long, default_value_t = shapes::BottleSize::default().body_height)]
    pub body_height: f64,
    /// Bottle shoulder height, metres.
    #[arg(long, default_value_t = shapes::BottleSize::default().shoulder_height)]
    pub shoulder_height: f64,
    /// Bottle neck radius, metres.
    #[arg(long, default_value_t = shapes::BottleSize::default().neck_radius)]
    pub neck_radius: f64,
    /// Bottle neck height, metres.
    #[arg(long, default_value_t = shapes::BottleSize::default().neck_height)]
    pub neck_height: f64,
}

pub fn run(cmd: MeshCommand) -> CliResult {
    match cmd {
        MeshCommand::Info(a) => info(a),
        MeshCommand::Make(a) => make(a),
    }
}

fn positive(name: &str, v: f64) -> CliResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(input(format!(
            "--{name} must be a positive number, got {v}"
        )))
    }
}

fn xyz(v: Vec3) -> serde_json::Value {
    serde_json::to_value(Xyz::from(v)).unwrap_or_default()
}

fn info(a: InfoArgs) -> CliResult {
    let scale = positive("scale", a.scale)?;
    let density = positive("density", a.density)?;
    let mut mesh = graspkit_geometry::load_mesh(&a.file)?;
    if scale != 1.0 {
        mesh = mesh.scaled(scale);
    }
    let report = validate(&mesh);
    let mut warnings = report.warnings.clone();
    let mp = mass::mass_properties(&mesh, &report, density, &mut warnings);
    let rho = mass::max_distance(&mesh, mp.center_of_mass);
    let (sphere_center, sphere_radius) = mass::bounding_sphere(&mesh);
    let pca = mass::principal_axes(&mesh);
    let inertia: Vec<[f64; 3]> = (0..3)
        .map(|r| {
            [
                mp.inertia.col(0)[r],
                mp.inertia.col(1)[r],
                mp.inertia.col(2)[r],
            ]
        })
        .collect();
    if a.json {
        return print_json(&json!({
            "file": a.file.display().to_string(),
            "scale": scale,
            "vertices": report.vertices,
            "triangles": report.triangles,
            "degenerate_triangles": report.degenerate_triangles,
            "boundary_edges": report.boundary_edges,
            "non_manifold_edges": report.non_manifold_edges,
            "watertight": report.watertight,
            "orientation_consistent": report.orientation_consistent,
            "bbox_min": xyz(report.bbox_min),
            "bbox_max": xyz(report.bbox_max),
            "area": mesh.area(),
            "volume": mp.volume,
            "density": mp.density,
            "mass": mp.mass,
            "center_of_mass": xyz(mp.center_of_mass),
            "inertia": inertia,
            "mass_properties_from": mp.source.as_str(),
            "rho": rho,
            "torque_scale": if rho > 0.0 { 1.0 / rho } else { 0.0 },
            "bounding_sphere": {"center": xyz(sphere_center), "radius": sphere_radius},
            "principal_axes": {
                "centroid": xyz(pca.centroid),
                "axes": pca.axes.iter().map(|v| xyz(*v)).collect::<Vec<_>>(),
                "variances": pca.variances,
            },
            "units_hint": report.units_hint,
            "warnings": warnings,
        }));
    }
    let v = |p: Vec3| format!("({:.6}, {:.6}, {:.6})", p.x, p.y, p.z);
    let mut out = String::new();
    let _ = writeln!(out, "file                 {}", a.file.display());
    let _ = writeln!(out, "vertices             {}", report.vertices);
    let _ = writeln!(
        out,
        "triangles            {} ({} degenerate)",
        report.triangles, report.degenerate_triangles
    );
    let _ = writeln!(out, "boundary edges       {}", report.boundary_edges);
    let _ = writeln!(out, "non-manifold edges   {}", report.non_manifold_edges);
    let _ = writeln!(
        out,
        "watertight           {}",
        if report.watertight { "yes" } else { "no" }
    );
    let _ = writeln!(
        out,
        "orientation          {}",
        if report.orientation_consistent {
            "consistent"
        } else {
            "inconsistent"
        }
    );
    let _ = writeln!(
        out,
        "bounding box         {} .. {} m",
        v(report.bbox_min),
        v(report.bbox_max)
    );
    let _ = writeln!(out, "area                 {:.6e} m²", mesh.area());
    let _ = writeln!(
        out,
        "volume               {:.6e} m³ (from {})",
        mp.volume,
        mp.source.as_str()
    );
    let _ = writeln!(
        out,
        "mass                 {:.6} kg at {} kg/m³",
        mp.mass, mp.density
    );
    let _ = writeln!(out, "centre of mass       {} m", v(mp.center_of_mass));
    for (i, row) in inertia.iter().enumerate() {
        let label = if i == 0 { "inertia (kg·m², CoM)" } else { "" };
        let _ = writeln!(
            out,
            "{label:<21}[{:+.6e} {:+.6e} {:+.6e}]",
            row[0], row[1], row[2]
        );
    }
    let _ = writeln!(
        out,
        "rho                  {rho:.6} m (torque scale {:.4} 1/m)",
        if rho > 0.0 { 1.0 / rho } else { 0.0 }
    );
    let _ = writeln!(
        out,
        "bounding sphere      {} r = {sphere_radius:.6} m",
        v(sphere_center)
    );
    let _ = writeln!(
        out,
        "principal axes       {} {} {}",
        v(pca.axes[0]),
        v(pca.axes[1]),
        v(pca.axes[2])
    );
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    emit(&out)
}

fn make(a: MakeArgs) -> CliResult {
    if a.segments < 3 {
        return Err(input(format!(
            "--segments must be at least 3, got {}",
            a.segments
        )));
    }
    if a.segments > 100_000 || a.rings > 100_000 {
        return Err(input("--segments and --rings are limited to 100000"));
    }
    let rings = a.rings.max(1);
    let mesh = match a.shape {
        Shape::Box => {
            if a.size.len() != 3 {
                return Err(input(format!(
                    "--size needs three lengths X,Y,Z, got {}",
                    a.size.len()
                )));
            }
            for (axis, v) in ["x", "y", "z"].iter().zip(&a.size) {
                positive(&format!("size ({axis})"), *v)?;
            }
            shapes::cuboid(Vec3::new(a.size[0], a.size[1], a.size[2]))
        }
        Shape::Sphere => {
            let r = positive("radius", a.radius.unwrap_or(0.03))?;
            if rings < 2 {
                return Err(input("--rings must be at least 2 for a sphere"));
            }
            shapes::sphere(r, a.segments, rings)
        }
        Shape::Cylinder => shapes::cylinder(
            positive("radius", a.radius.unwrap_or(0.03))?,
            positive("height", a.height)?,
            a.segments,
        ),
        Shape::Capsule => {
            let r = positive("radius", a.radius.unwrap_or(0.02))?;
            let length = positive("length", a.length)?;
            shapes::capsule(r, length, a.segments, rings)
        }
        Shape::Bottle => {
            let size = shapes::BottleSize {
                body_radius: positive("body-radius", a.body_radius)?,
                body_height: positive("body-height", a.body_height)?,
                shoulder_height: positive("shoulder-height", a.shoulder_height)?,
                neck_radius: positive("neck-radius", a.neck_radius)?,
                neck_height: positive("neck-height", a.neck_height)?,
            };
            if size.neck_radius > size.body_radius {
                return Err(input("--neck-radius must not exceed --body-radius"));
            }
            shapes::bottle(size, a.segments, rings)
        }
        Shape::Cup => {
            let r = positive("radius", a.radius.unwrap_or(0.04))?;
            let h = positive("height", a.height)?;
            let wall = positive("wall", a.wall)?;
            if wall >= r || wall >= h {
                return Err(input("--wall must be thinner than --radius and --height"));
            }
            shapes::cup(r, h, wall, a.segments)
        }
    };
    write_mesh(&mesh, &a.output)?;
    eprintln!(
        "wrote {} ({} vertices, {} triangles)",
        a.output.display(),
        mesh.vertices().len(),
        mesh.triangles().len()
    );
    Ok(())
}
