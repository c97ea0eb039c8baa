//! `graspkit`: grasp analysis from the command line. This crate only parses arguments,
//! calls the libraries and prints; see the library crates for the methods.

mod error;
mod mesh_cmd;
mod quality_cmd;

use clap::{Parser, Subcommand};
use error::CliError;

#[derive(Parser)]
#[command(
    name = "graspkit",
    version,
    about = "Robot grasp analysis: object meshes, contacts and the Ferrari-Canny grasp quality",
    long_about = "Robot grasp analysis: object meshes, contacts and the Ferrari-Canny grasp quality.\n\n\
        Units are SI (metres, radians, newtons). Results go to stdout (JSON with --json), \
        messages to stderr. Exit codes: 0 success, 2 bad input or usage, 1 internal failure.",
    after_help = "Examples:\n  graspkit mesh make bottle -o bottle.stl\n  graspkit mesh info bottle.stl\n  graspkit quality contacts.json --json"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Inspect, validate and generate object meshes.
    #[command(subcommand)]
    Mesh(mesh_cmd::MeshCommand),
    /// Score a grasp given as contacts: force closure, Ferrari-Canny epsilon, GWS volume.
    Quality(quality_cmd::QualityArgs),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Mesh(cmd) => mesh_cmd::run(cmd),
        Command::Quality(args) => quality_cmd::run(args),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(match e {
            CliError::Input(_) => 2,
            CliError::Internal(_) => 1,
        });
    }
}
