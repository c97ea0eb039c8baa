//! `graspkit mesh info` and `graspkit mesh make`.

use crate::error::usage;
use crate::error::{CliResult, emit, print_json, warn_all};
use crate::values::{positive, rings, segments};
use clap::{Args, Subcommand, ValueEnum};
use graspkit::mesh::{
    BottleSize, DEFAULT_DENSITY, DEFAULT_RINGS, DEFAULT_SEGMENTS, Household, Part,
};
use graspkit::mesh::{MeshInfoRequest, ShapeSpec, make_mesh, mesh_info};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum MeshCommand {
    /// Validate a mesh and report its mass properties, rho and principal axes.
    #[command(
        after_help = "Examples:\n  graspkit mesh info mug.obj\n  graspkit mesh info part.stl --scale 0.001 --json\n  graspkit mesh info scan.ply --density 700"
    )]
    Info(InfoArgs),
    /// Write a parametric object (box, sphere, cylinder, capsule, bottle, cup, banana, a test part, or one of the design paper's objects) as STL or OBJ.
    #[command(
        after_help = "Examples:\n  graspkit mesh make bottle -o bottle.stl\n  graspkit mesh make box --size 0.05,0.08,0.12 -o box.obj\n  graspkit mesh make cylinder --radius 0.033 --height 0.12 --segments 128 -o can.stl\n  graspkit mesh make capsule --radius 0.02 --length 0.06 -o capsule.stl\n  graspkit mesh make banana -o banana.stl\n  graspkit mesh make l-bracket -o bracket.stl"
    )]
    Make(MakeArgs),
}

#[derive(Args)]
pub struct InfoArgs {
    /// Mesh file: .stl (ASCII or binary), .obj or .ply (ASCII or binary).
    pub file: PathBuf,
    /// Multiply every coordinate by S first (e.g. 0.001 for a file in millimetres).
    #[arg(long, value_name = "S", default_value_t = 1.0, value_parser = positive)]
    pub scale: f64,
    /// Uniform density for mass and inertia, kg/m³.
    #[arg(long, value_name = "KG_PER_M3", default_value_t = DEFAULT_DENSITY, value_parser = positive)]
    pub density: f64,
    /// Print machine-readable JSON.
    #[arg(long)]
    pub json: bool,
}

/// What `mesh make` builds: a parametric shape, or one of the synthesis table's test parts
/// (their names come from [`Part::name`], so the list cannot drift from the library).
#[derive(Clone, Copy)]
pub enum Shape {
    Box,
    Sphere,
    Cylinder,
    Capsule,
    Bottle,
    Cup,
    Banana,
    /// Fixed sizes; docs/synthesis-table.md.
    Part(Part),
    /// One of the modular-grasping paper's objects, fixed sizes (its cup is `cup` with
    /// the defaults).
    Household(Household),
}

const SHAPES: [Shape; 19] = [
    Shape::Box,
    Shape::Sphere,
    Shape::Cylinder,
    Shape::Capsule,
    Shape::Bottle,
    Shape::Cup,
    Shape::Banana,
    Shape::Part(Part::ALL[0]),
    Shape::Part(Part::ALL[1]),
    Shape::Part(Part::ALL[2]),
    Shape::Part(Part::ALL[3]),
    Shape::Part(Part::ALL[4]),
    Shape::Part(Part::ALL[5]),
    Shape::Household(Household::Ketchup),
    Shape::Household(Household::Phone),
    Shape::Household(Household::Book),
    Shape::Household(Household::Flask),
    Shape::Household(Household::Glass),
    Shape::Household(Household::Aircraft),
];

impl ValueEnum for Shape {
    fn value_variants<'a>() -> &'a [Self] {
        &SHAPES
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        let (name, help) = match self {
            Shape::Box => ("box", "--size X,Y,Z"),
            Shape::Sphere => ("sphere", "--radius (0.03)"),
            Shape::Cylinder => ("cylinder", "--radius (0.03), --height (0.1)"),
            Shape::Capsule => ("capsule", "--radius (0.02), --length (0.08)"),
            Shape::Bottle => ("bottle", "--body-radius, --neck-radius, ..."),
            Shape::Cup => (
                "cup",
                "a mug without its handle: --radius, --height, --wall",
            ),
            Shape::Banana => (
                "banana",
                "a thin curved object: --radius (0.018), --length along it (0.18), --bend (1.2 rad)",
            ),
            Shape::Part(p) => (p.name(), "a test part of the synthesis table (fixed size)"),
            Shape::Household(h) => (
                h.name(),
                "an object of the modular-grasping paper (fixed size; also a built-in --object)",
            ),
        };
        Some(clap::builder::PossibleValue::new(name).help(help))
    }
}

#[derive(Args)]
pub struct MakeArgs {
    pub shape: Shape,
    /// Output file (.stl binary or .obj).
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    /// Box edge lengths X,Y,Z in metres.
    #[arg(long, value_name = "X,Y,Z", value_delimiter = ',', default_values_t = [0.05, 0.05, 0.05], value_parser = positive)]
    pub size: Vec<f64>,
    /// Radius in metres (sphere 0.03, cylinder 0.03, capsule 0.02, cup 0.04, banana 0.018 by
    /// default).
    #[arg(long, value_parser = positive)]
    pub radius: Option<f64>,
    /// Cylinder or cup height in metres.
    #[arg(long, default_value_t = 0.1, value_parser = positive)]
    pub height: f64,
    /// Cup wall and base thickness, metres.
    #[arg(long, default_value_t = 0.005, value_parser = positive)]
    pub wall: f64,
    /// Capsule: distance between the hemisphere centres (0.08); banana: tip to tip along
    /// its arc (0.18); metres.
    #[arg(long, value_parser = positive)]
    pub length: Option<f64>,
    /// Banana: how far its axis turns from tip to tip, radians.
    #[arg(long, default_value_t = 1.2, value_parser = positive)]
    pub bend: f64,
    /// Vertices around each ring of a round shape.
    #[arg(long, default_value_t = DEFAULT_SEGMENTS, value_parser = segments)]
    pub segments: usize,
    /// Rings from pole to pole (sphere), per hemisphere (capsule) or in the shoulder (bottle).
    #[arg(long, default_value_t = DEFAULT_RINGS, value_parser = rings)]
    pub rings: usize,
    /// Bottle body radius, metres.
    #[arg(long, default_value_t = BottleSize::default().body_radius, value_parser = positive)]
    pub body_radius: f64,
    /// Bottle body height, metres.
    #[arg(long, default_value_t = BottleSize::default().body_height, value_parser = positive)]
    pub body_height: f64,
    /// Bottle shoulder height, metres.
    #[arg(long, default_value_t = BottleSize::default().shoulder_height, value_parser = positive)]
    pub shoulder_height: f64,
    /// Bottle neck radius, metres.
    #[arg(long, default_value_t = BottleSize::default().neck_radius, value_parser = positive)]
    pub neck_radius: f64,
    /// Bottle neck height, metres.
    #[arg(long, default_value_t = BottleSize::default().neck_height, value_parser = positive)]
    pub neck_height: f64,
}

pub fn run(cmd: MeshCommand) -> CliResult {
    match cmd {
        MeshCommand::Info(a) => {
            let info = mesh_info(&MeshInfoRequest {
                file: a.file,
                scale: a.scale,
                density: a.density,
            })?;
            if a.json {
                return print_json(&info);
            }
            warn_all(&info.warnings);
            emit(&info.to_string())
        }
        MeshCommand::Make(a) => {
            if a.size.len() != 3 {
                return Err(usage(format!(
                    "--size needs three lengths X,Y,Z, got {}",
                    a.size.len()
                )));
            }
            let made = make_mesh(&shape(&a), &a.output)?;
            eprintln!(
                "wrote {} ({} vertices, {} triangles)",
                made.file.display(),
                made.vertices,
                made.triangles
            );
            Ok(())
        }
    }
}

fn shape(a: &MakeArgs) -> ShapeSpec {
    let (segments, rings) = (a.segments, a.rings);
    match a.shape {
        Shape::Box => ShapeSpec::Box {
            size: [a.size[0], a.size[1], a.size[2]],
        },
        Shape::Sphere => ShapeSpec::Sphere {
            radius: a.radius.unwrap_or(0.03),
            segments,
            rings,
        },
        Shape::Cylinder => ShapeSpec::Cylinder {
            radius: a.radius.unwrap_or(0.03),
            height: a.height,
            segments,
        },
        Shape::Capsule => ShapeSpec::Capsule {
            radius: a.radius.unwrap_or(0.02),
            length: a.length.unwrap_or(0.08),
            segments,
            rings,
        },
        Shape::Bottle => ShapeSpec::Bottle {
            size: BottleSize {
                body_radius: a.body_radius,
                body_height: a.body_height,
                shoulder_height: a.shoulder_height,
                neck_radius: a.neck_radius,
                neck_height: a.neck_height,
            },
            segments,
            rings,
        },
        Shape::Banana => ShapeSpec::Banana {
            radius: a.radius.unwrap_or(0.018),
            length: a.length.unwrap_or(0.18),
            bend: a.bend,
            segments,
            rings,
        },
        Shape::Cup => ShapeSpec::Cup {
            radius: a.radius.unwrap_or(0.04),
            height: a.height,
            wall: a.wall,
            segments,
        },
        Shape::Part(part) => ShapeSpec::Part { part },
        Shape::Household(object) => ShapeSpec::Household { object },
    }
}
