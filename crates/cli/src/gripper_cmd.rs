//! `graspkit gripper list|show` and `graspkit grasp eval`.

use crate::error::{CliError, CliResult, emit, input, print_json};
use clap::{Args, Subcommand};
use graspkit_geometry::{MeshQuery, mass, validate};
use graspkit_gripper::{Gripper, ObjectFrame, Pose, builtin, evaluate_grasp};
use graspkit_quality::{DEFAULT_EDGES, DEFAULT_MU};
use graspkit_spatial::{QuatXyzw, Vec3, Xyz};
use serde::Deserialize;
use serde_json::json;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum GripperCommand {
    /// Write a gripper as URDF + grasp-metadata sidecar + meshes into a folder.
    #[command(
        after_help = "Examples:\n  graspkit gripper export barrett -o barrett/\n  graspkit gripper show barrett/barrett.urdf"
    )]
    Export {
        /// Built-in name, or a .urdf file.
        name: String,
        /// Grasp-metadata sidecar of a URDF (default: the URDF path with .yaml).
        #[arg(long)]
        sidecar: Option<PathBuf>,
        /// Output folder (created if missing).
        #[arg(short, long, value_name = "DIR")]
        output: PathBuf,
    },
    /// List the built-in grippers.
    #[command(after_help = "Examples:\n  graspkit gripper list\n  graspkit gripper list --json")]
    List {
        #[arg(long)]
        json: bool,
    },
    /// Show a gripper's links, joints, grasp frame, eigengrasps and contact sets.
    #[command(
        after_help = "Examples:\n  graspkit gripper show robotiq-2f85\n  graspkit gripper show panda-hand --json\n  graspkit gripper show my_hand.urdf --sidecar my_hand.yaml"
    )]
    Show {
        /// Built-in name, or a .urdf file.
        name: String,
        /// Grasp-metadata sidecar of a URDF (default: the URDF path with .yaml).
        #[arg(long)]
        sidecar: Option<PathBuf>,
        #[arg(long)]
        json: bool,
    },
}

#[derive(Subcommand)]
pub enum GraspCommand {
    /// Pose a gripper at X_OG on an object, optionally close it, and score the contacts.
    Eval(EvalArgs),
}

#[derive(Args)]
#[command(
    after_help = "POSE.json (X_OG: the grasp frame G in the object frame O; joints optional, default fully open):\n  \
{\"position\": {\"x\": 0, \"y\": 0, \"z\": 0.03}, \"orientation\": {\"x\": 1, \"y\": 0, \"z\": 0, \"w\": 0},\n   \
\"joints\": {\"left_finger_joint\": 0.0425}}\n\n\
Examples:\n  graspkit grasp eval --object box.stl --gripper robotiq-2f85 --pose pose.json --close\n  \
graspkit grasp eval --object mug.obj --gripper robotiq-2f85 --pose pose.json --close --mu 0.4 --json\n  \
graspkit grasp eval --object ball.stl --gripper barrett --pose above.json --approach --close --export scene.obj"
)]
pub struct EvalArgs {
    /// Object mesh (.stl, .obj, .ply), metres.
    #[arg(long)]
    pub object: PathBuf,
    /// Built-in gripper name (see `graspkit gripper list`) or a .urdf file.
    #[arg(long)]
    pub gripper: String,
    /// Grasp-metadata sidecar of a URDF gripper (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    /// Grasp pose file (JSON), see below.
    #[arg(long)]
    pub pose: PathBuf,
    /// Close the hand from the given joints until its links touch the object.
    #[arg(long)]
    pub close: bool,
    /// First move the gripper along +z of G (toward the object) until it touches.
    #[arg(long)]
    pub approach: bool,
    /// Longest approach, metres.
    #[arg(long, default_value_t = 0.5)]
    pub approach_distance: f64,
    /// A scene obstacle mesh in the object frame (a table, a bin wall); repeatable. Links
    /// that overlap one are reported under `obstacle_collision`.
    #[arg(long, value_name = "MESH")]
    pub obstacle: Vec<PathBuf>,
    /// Write the object, the posed gripper and contact markers to this file: binary glTF
    /// (`.glb`, coloured) or Wavefront OBJ (`.obj`), in the object frame, metres.
    #[arg(long, value_name = "FILE.glb|FILE.obj")]
    pub export: Option<PathBuf>,
    /// Multiply the object's coordinates by S first.
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Friction coefficient.
    #[arg(long, default_value_t = DEFAULT_MU)]
    pub mu: f64,
    /// Friction cone edges.
    #[arg(long, default_value_t = DEFAULT_EDGES)]
    pub edges: usize,
    #[arg(long)]
    pub json: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseFile {
    position: Xyz,
    orientation: QuatXyzw,
    #[serde(default)]
    joints: BTreeMap<String, f64>,
}

/// A built-in gripper by name, or a URDF file with its sidecar (`--sidecar`, default: the
/// URDF's path with extension `.yaml`).
pub fn find(name: &str, sidecar: Option<&PathBuf>) -> CliResult<Gripper> {
    if let Some(g) = builtin::builtin(name) {
        return Ok(g);
    }
    let path = PathBuf::from(name);
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"))
    {
        let side = sidecar
            .cloned()
            .unwrap_or_else(|| path.with_extension("yaml"));
        return graspkit_gripper::urdf::load_gripper_files(&path, &side, &[]).map_err(input);
    }
    Err(input(format!(
        "unknown gripper '{name}': built-in grippers are {}, or give a .urdf file (with --sidecar)",
        builtin::NAMES.join(", ")
    )))
}

pub fn run_gripper(cmd: GripperCommand) -> CliResult {
    match cmd {
        GripperCommand::List { json } => {
            let rows: Vec<_> = builtin::NAMES
                .iter()
                .filter_map(|n| builtin::builtin(n))
                .collect();
            if json {
                return print_json(&json!(
                    rows.iter()
                        .map(|g| json!({
                            "name": g.name,
                            "links": g.links.len(),
                            "joints": g.joints.len(),
                            "actuated": g.actuated_joints().count(),
                            "eigengrasps": g.eigengrasps.basis.len(),
                        }))
                        .collect::<Vec<_>>()
                ));
            }
            let mut out = String::new();
            for g in rows {
                let _ = writeln!(
                    out,
                    "{:<16} {} links, {} joints ({} actuated), {} eigengrasps",
                    g.name,
                    g.links.len(),
                    g.joints.len(),
                    g.actuated_joints().count(),
                    g.eigengrasps.basis.len()
                );
            }
            emit(&out)
        }
        GripperCommand::Export {
            name,
            sidecar,
            output,
        } => {
            let g = find(&name, sidecar.as_ref())?;
            let urdf = graspkit_gripper::export::export_gripper(&g, &output).map_err(input)?;
            eprintln!(
                "wrote {} and {}",
                urdf.display(),
                urdf.with_extension("yaml").display()
            );
            Ok(())
        }
        GripperCommand::Show {
            name,
            sidecar,
            json,
        } => {
            let g = find(&name, sidecar.as_ref())?;
            let v = describe(&g);
            if json {
                return print_json(&v);
            }
            let s = serde_json::to_string_pretty(&v).map_err(|e| CliError::Internal(e.into()))?;
            emit(&(s + "\n"))
        }
    }
}

fn describe(g: &Gripper) -> serde_json::Value {
    let pose = |p: &Pose| json!({"position": Xyz::from(p.translation), "orientation": QuatXyzw::from(p.rotation)});
    json!({
        "name": g.name,
        "X_EG": pose(&g.X_EG),
        "links": g.links.iter().map(|l| json!({"name": l.name, "collision_shapes": l.collision.len()})).collect::<Vec<_>>(),
        "joints": g.joints.iter().map(|j| json!({
            "name": j.name,
            "type": j.kind.as_str(),
            "parent": g.links[j.parent].name,
            "child": g.links[j.child].name,
            "axis": Xyz::from(j.axis),
            "lower": j.lower,
            "upper": j.upper,
            "mimic": j.mimic.map(|m| json!({"joint": g.joints[m.joint].name, "multiplier": m.multiplier, "offset": m.offset})),
            "closing_velocity": j.closing_velocity,
            "effort": j.effort,
            "spring": j.spring.map(|s| json!({"stiffness": s.stiffness, "rest": s.rest})),
        })).collect::<Vec<_>>(),
        "eigengrasps": {"mean": g.eigengrasps.mean, "basis": g.eigengrasps.basis, "bounds": g.eigengrasps.bounds},
        "contact_sets": g.contact_sets.iter().map(|s| json!({"name": s.name, "contacts": s.contacts.len()})).collect::<Vec<_>>(),
    })
}

pub fn run_grasp(cmd: GraspCommand) -> CliResult {
    let GraspCommand::Eval(a) = cmd;
    let g = find(&a.gripper, a.sidecar.as_ref())?;
    if !(a.scale.is_finite() && a.scale > 0.0) {
        return Err(input(format!(
            "--scale must be a positive number, got {}",
            a.scale
        )));
    }
    if !(a.mu.is_finite() && a.mu >= 0.0 && (3..=256).contains(&a.edges)) {
        return Err(input("--mu must be >= 0 and --edges between 3 and 256"));
    }
    let (X_OG, q) = read_pose_file(&a.pose, &g)?;
    let mut mesh = graspkit_geometry::load_mesh(&a.object)?;
    if a.scale != 1.0 {
        mesh = mesh.scaled(a.scale);
    }
    let report = validate(&mesh);
    let mut warnings = report.warnings.clone();
    let mp = mass::mass_properties(&mesh, &report, mass::DEFAULT_DENSITY, &mut warnings);
    let rho = mass::max_distance(&mesh, mp.center_of_mass);
    let object = MeshQuery::new(&mesh, &report);
    let frame = ObjectFrame {
        center: mp.center_of_mass,
        torque_scale: 1.0 / rho,
        mu: a.mu,
        edges: a.edges,
    };
    if !(a.approach_distance.is_finite() && a.approach_distance >= 0.0) {
        return Err(input(
            "--approach-distance must be a non-negative number of metres",
        ));
    }
    let (X_OG, approached) = if a.approach {
        let ap = graspkit_gripper::approach::approach(&g, &X_OG, &q, &object, a.approach_distance);
        (ap.X_OG, Some(ap.distance))
    } else {
        (X_OG, None)
    };
    let r = evaluate_grasp(&g, &object, &frame, &X_OG, &q, a.close);
    let mut obstacles = Vec::new();
    for path in &a.obstacle {
        let mut m = graspkit_geometry::load_mesh(path)?;
        if a.scale != 1.0 {
            m = m.scaled(a.scale);
        }
        let report = validate(&m);
        obstacles.push(MeshQuery::new(&m, &report));
    }
    let obstacle_hits =
        graspkit_gripper::collision::links_hitting_obstacles(&g, &X_OG, &r.q, &obstacles);
    if let Some(path) = &a.export {
        let scene = graspkit_gripper::scene::GraspScene::new(&mesh, &g, &X_OG, &r.q, &r.contacts);
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let bytes = match ext.as_deref() {
            Some("glb") => scene.to_glb(),
            Some("obj") => scene.to_obj().into_bytes(),
            _ => {
                return Err(input(format!(
                    "{}: --export needs a .glb or .obj file name",
                    path.display()
                )));
            }
        };
        graspkit_geometry::io::write_atomically(path, &bytes)
            .map_err(|e| input(format!("{}: {e}", path.display())))?;
        eprintln!("wrote {}", path.display());
    }
    let joints: BTreeMap<&str, f64> = g
        .joints
        .iter()
        .zip(&r.q)
        .map(|(j, v)| (j.name.as_str(), *v))
        .collect();
    let link = |l: usize| g.links[l].name.as_str();
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if a.json {
        return print_json(&json!({
            "contacts": r.contacts.iter().map(|c| json!({"link": link(c.link), "point": Xyz::from(c.point), "normal": Xyz::from(c.normal)})).collect::<Vec<_>>(),
            "quality": {"epsilon": r.quality.epsilon, "volume": r.quality.volume, "force_closure": r.quality.force_closure},
            "joints": joints,
            "collision": r.collision.iter().map(|&l| link(l)).collect::<Vec<_>>(),
            "self_collision": r.self_collision.iter().map(|&(a, b)| [link(a), link(b)]).collect::<Vec<_>>(),
            "obstacle_collision": obstacle_hits.iter().map(|&l| link(l)).collect::<Vec<_>>(),
            "pose": {"position": Xyz::from(X_OG.translation), "orientation": QuatXyzw::from(X_OG.rotation)},
            "approach_distance": approached,
        }));
    }
    let mut out = String::new();
    let _ = writeln!(out, "contacts        {}", r.contacts.len());
    for c in &r.contacts {
        let _ = writeln!(
            out,
            "  {:<14} at ({:.5}, {:.5}, {:.5}) m, normal ({:.3}, {:.3}, {:.3})",
            link(c.link),
            c.point.x,
            c.point.y,
            c.point.z,
            c.normal.x,
            c.normal.y,
            c.normal.z
        );
    }
    let _ = writeln!(
        out,
        "force closure   {}",
        if r.quality.force_closure { "yes" } else { "no" }
    );
    let _ = writeln!(out, "epsilon (L1)    {:.6}", r.quality.epsilon);
    let _ = writeln!(out, "GWS volume      {:.6e}", r.quality.volume);
    for (j, v) in &joints {
        let _ = writeln!(out, "joint           {j} = {v:.6}");
    }
    let collision: Vec<_> = r.collision.iter().map(|&l| link(l)).collect();
    let _ = writeln!(
        out,
        "collision       {}",
        if collision.is_empty() {
            "none".to_string()
        } else {
            collision.join(", ")
        }
    );
    if !a.obstacle.is_empty() {
        let hits: Vec<_> = obstacle_hits.iter().map(|&l| link(l)).collect();
        let _ = writeln!(
            out,
            "obstacles       {}",
            if hits.is_empty() {
                "clear".to_string()
            } else {
                hits.join(", ")
            }
        );
    }
    emit(&out)
}

/// A grasp pose file (JSON `{position, orientation, joints}`): `X_OG` and the joint values
/// (unnamed joints at the open posture, all clamped to their limits).
pub fn read_pose_file(path: &std::path::Path, g: &Gripper) -> CliResult<(Pose, Vec<f64>)> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| input(format!("{name}: {e}")))?;
    let pose: PoseFile = serde_json::from_str(&text).map_err(|e| input(format!("{name}: {e}")))?;
    if !pose.position.is_finite() {
        return Err(input(format!(
            "{name}: position has a non-finite component"
        )));
    }
    let rotation = pose
        .orientation
        .to_unit()
        .map_err(|e| input(format!("{name}: orientation: {e}")))?;
    let X_OG = Pose::from_parts(Vec3::from(pose.position), rotation);
    let mut q = g.open_posture();
    for (joint, value) in &pose.joints {
        let j = g.joint_index(joint).ok_or_else(|| {
            let known: Vec<_> = g.joints.iter().map(|j| j.name.as_str()).collect();
            input(format!(
                "{name}: joints.{joint}: no such joint in {} (joints: {})",
                g.name,
                known.join(", ")
            ))
        })?;
        if !value.is_finite() {
            return Err(input(format!(
                "{name}: joints.{joint}: value must be finite"
            )));
        }
        q[j] = *value;
    }
    g.clamp(&mut q);
    Ok((X_OG, q))
}
