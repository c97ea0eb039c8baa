//! `graspkit gripper list|show|export` and `graspkit grasp eval`.

use crate::error::{CliResult, emit, print_json, warn_all};
use crate::values::{non_negative, positive};
use clap::{Args, Subcommand};
use graspkit::GripperRef;
use graspkit::grasp::{EvalRequest, evaluate_pose};
use graspkit::gripper::{GripperDescription, builtin_grippers, export_gripper, resolve_gripper};
use graspkit::quality::{DEFAULT_EDGES, DEFAULT_MU};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum GripperCommand {
    /// Write a gripper as URDF + grasp-metadata sidecar + meshes into a folder.
    #[command(
        after_help = "Examples:\n  graspkit gripper export barrett -o barrett/\n  graspkit gripper show barrett/barrett.urdf"
    )]
    Export {
        #[command(flatten)]
        gripper: GripperFlag,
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
        #[command(flatten)]
        gripper: GripperFlag,
        #[arg(long)]
        json: bool,
    },
}

/// A gripper given as a positional name: built-in, or a .urdf file with its sidecar.
#[derive(Args)]
pub struct GripperFlag {
    /// Built-in name, or a .urdf file.
    pub name: String,
    /// Grasp-metadata sidecar of a URDF (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
}

impl GripperFlag {
    fn to_ref(&self) -> GripperRef {
        GripperRef {
            name: self.name.clone(),
            sidecar: self.sidecar.clone(),
        }
    }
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
    #[arg(long, default_value_t = 0.5, value_parser = non_negative)]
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
    #[arg(long, default_value_t = 1.0, value_parser = positive)]
    pub scale: f64,
    /// Friction coefficient.
    #[arg(long, default_value_t = DEFAULT_MU, value_parser = non_negative)]
    pub mu: f64,
    /// Friction cone edges.
    #[arg(long, default_value_t = DEFAULT_EDGES)]
    pub edges: usize,
    #[arg(long)]
    pub json: bool,
}

pub fn run_gripper(cmd: GripperCommand) -> CliResult {
    match cmd {
        GripperCommand::List { json } => {
            let rows = builtin_grippers();
            if json {
                return print_json(&rows);
            }
            emit(&graspkit::text::gripper_table(&rows))
        }
        GripperCommand::Export { gripper, output } => {
            let written = export_gripper(&gripper.to_ref(), &output)?;
            eprintln!(
                "wrote {} and {}",
                written.urdf.display(),
                written.sidecar.display()
            );
            Ok(())
        }
        GripperCommand::Show { gripper, json: _ } => {
            // The description is structured data; it prints as JSON either way.
            let g = resolve_gripper(&gripper.to_ref())?;
            print_json(&GripperDescription::of(&g))
        }
    }
}

pub fn run_grasp(cmd: GraspCommand) -> CliResult {
    let GraspCommand::Eval(a) = cmd;
    let r = evaluate_pose(&EvalRequest {
        object: a.object,
        scale: a.scale,
        gripper: GripperRef {
            name: a.gripper,
            sidecar: a.sidecar,
        },
        pose: a.pose,
        close: a.close,
        approach: a.approach.then_some(a.approach_distance),
        obstacles: a.obstacle,
        export: a.export,
        mu: a.mu,
        edges: a.edges,
    })?;
    if let Some(p) = &r.exported {
        eprintln!("wrote {}", p.display());
    }
    warn_all(&r.warnings);
    if a.json {
        return print_json(&r);
    }
    emit(&r.to_string())
}
