//! `graspkit db`: the grasp database (import, export, list, review).

use crate::error::{CliError, CliResult, emit, input, print_json};
use clap::{Args, Subcommand};
use graspkit_database::{DbError, GraspDb, ObjectProperties, Review};
use graspkit_grasp_file::{GraspFile, Syntax};
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum DbCommand {
    /// Import a grasp file (YAML or JSON) in one transaction: all of it or nothing.
    #[command(
        after_help = "Examples:\n  graspkit db import bottle_grasps.yaml --db grasps.db\n  graspkit db import new.json --db grasps.db --replace"
    )]
    Import {
        file: PathBuf,
        #[arg(long)]
        db: PathBuf,
        /// Remove the object's grasps for this gripper first (same transaction).
        #[arg(long)]
        replace: bool,
    },
    /// Write an object's grasps (rejected ones left out) as a grasp file.
    #[command(
        after_help = "Examples:\n  graspkit db export --db grasps.db --object bottle -o bottle.yaml"
    )]
    Export {
        #[arg(long)]
        db: PathBuf,
        #[arg(long)]
        object: String,
        /// Gripper (default: the one with most grasps of this object).
        #[arg(long)]
        gripper: Option<String>,
        /// Output file (default: stdout, YAML; the extension picks the syntax).
        #[arg(short, long)]
        out: Option<PathBuf>,
    },
    /// Objects and their grasp counts per gripper (accepted, rejected).
    List {
        #[arg(long)]
        db: PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// Human review: accept or reject grasps by id (selection skips rejected ones).
    #[command(
        after_help = "Examples:\n  graspkit db review --db grasps.db --reject 12 40 --reason \"fingers hit the handle\"\n  graspkit db review --db grasps.db --accept 3"
    )]
    Review(ReviewArgs),
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("verdict").required(true).args(["accept", "reject", "reset"])))]
pub struct ReviewArgs {
    #[arg(long)]
    pub db: PathBuf,
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub accept: Vec<i64>,
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub reject: Vec<i64>,
    /// Back to pending.
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub reset: Vec<i64>,
    #[arg(long)]
    pub reason: Option<String>,
}

fn db_error(e: DbError) -> CliError {
    match e {
        DbError::Sqlite { .. } => CliError::Internal(e.into()),
        _ => CliError::Input(e.into()),
    }
}

/// Opens the database, refusing a directory or an unreadable path with a clear message.
pub fn open(path: &Path) -> CliResult<GraspDb> {
    if path.is_dir() {
        return Err(input(format!(
            "{}: is a directory, not a database file",
            path.display()
        )));
    }
    GraspDb::open(path).map_err(|e| match e {
        // Not a database, or no permission: the user's file is at fault.
        DbError::Sqlite { .. } => CliError::Input(e.into()),
        other => db_error(other),
    })
}

/// The object's properties for the database from its mesh file: content hash and mass
/// properties at the file's scale. The mesh path is tried as given and relative to the
/// grasp file; when it cannot be read, nothing is known (the import goes on).
pub fn object_properties(grasp_file: &Path, f: &GraspFile) -> ObjectProperties {
    let m = Path::new(&f.object.mesh);
    let candidates = [
        m.to_path_buf(),
        grasp_file.parent().unwrap_or(Path::new(".")).join(m),
    ];
    let Some(path) = candidates.iter().find(|p| p.is_file()) else {
        return ObjectProperties::default();
    };
    let mut props = ObjectProperties {
        mesh_sha256: graspkit_database::sha256_file(path).ok(),
        ..Default::default()
    };
    if let Ok(mesh) = graspkit_geometry::load_mesh(path) {
        let mesh = mesh.scaled(f.object.scale);
        props = with_mass(props, &mesh);
    }
    props
}

/// Adds the mesh's mass properties (default density) to `props`.
pub fn with_mass(mut props: ObjectProperties, mesh: &graspkit_geometry::Mesh) -> ObjectProperties {
    use graspkit_geometry::mass;
    let report = graspkit_geometry::validate(mesh);
    let mp = mass::mass_properties(mesh, &report, mass::DEFAULT_DENSITY, &mut Vec::new());
    props.volume = Some(mp.volume);
    props.density = Some(mp.density);
    props.mass = Some(mp.mass);
    let i = mp.inertia;
    props.inertia = Some([
        [i.x_axis.x, i.y_axis.x, i.z_axis.x],
        [i.x_axis.y, i.y_axis.y, i.z_axis.y],
        [i.x_axis.z, i.y_axis.z, i.z_axis.z],
    ]);
    props.mass_source = Some(mp.source.as_str().to_string());
    props
}

pub fn run(cmd: DbCommand) -> CliResult {
    match cmd {
        DbCommand::Import { file, db, replace } => {
            let f = GraspFile::read(&file).map_err(input)?;
            let mut d = open(&db)?;
            let props = object_properties(&file, &f);
            let r = d
                .import(&f, &file.display().to_string(), &props, replace)
                .map_err(db_error)?;
            eprintln!(
                "imported {} grasps of {} with {} into {}{}",
                r.imported,
                r.object,
                r.gripper,
                db.display(),
                if r.replaced > 0 {
                    format!(" (replaced {})", r.replaced)
                } else {
                    String::new()
                }
            );
            Ok(())
        }
        DbCommand::Export {
            db,
            object,
            gripper,
            out,
        } => {
            let d = open(&db)?;
            let f = d.export(&object, gripper.as_deref()).map_err(db_error)?;
            match out {
                Some(p) => {
                    let syntax = Syntax::from_path(&p).unwrap_or(Syntax::Yaml);
                    f.write(&p, syntax)
                        .map_err(|e| input(format!("{}: {e}", p.display())))?;
                    eprintln!("wrote {} grasps to {}", f.grasps.len(), p.display());
                    Ok(())
                }
                None => emit(&f.to_text(Syntax::Yaml)),
            }
        }
        DbCommand::List { db, json } => {
            let d = open(&db)?;
            let objects = d.objects().map_err(db_error)?;
            if json {
                return print_json(&json!(objects.iter().map(|o| json!({
                    "name": o.name,
                    "mesh": o.mesh,
                    "mesh_sha256": o.mesh_sha256,
                    "mass": o.mass,
                    "grippers": o.grippers.iter().map(|(g, n, a, r)| json!({"gripper": g, "grasps": n, "accepted": a, "rejected": r})).collect::<Vec<_>>(),
                })).collect::<Vec<_>>()));
            }
            let mut s = String::new();
            for o in &objects {
                s.push_str(&format!("{}  ({})\n", o.name, o.mesh));
                for (g, n, a, r) in &o.grippers {
                    s.push_str(&format!(
                        "  {g:<16} {n:>7} grasps  {a} accepted  {r} rejected\n"
                    ));
                }
            }
            if objects.is_empty() {
                s.push_str("(no objects)\n");
            }
            emit(&s)
        }
        DbCommand::Review(a) => {
            let mut d = open(&a.db)?;
            let (ids, review) = if !a.accept.is_empty() {
                (a.accept, Review::Accepted)
            } else if !a.reject.is_empty() {
                (a.reject, Review::Rejected)
            } else {
                (a.reset, Review::Pending)
            };
            let n = d
                .review(&ids, review, a.reason.as_deref())
                .map_err(db_error)?;
            eprintln!("{n} grasps marked {}", review.as_str());
            Ok(())
        }
    }
}
