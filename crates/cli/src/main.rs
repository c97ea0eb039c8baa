//! `graspkit`: grasp analysis from the command line. Each command turns its flags into a
//! request, calls the `graspkit` library's use case and prints the report (a table, or
//! the report as JSON); see the library for the methods.

mod db_cmd;
mod design_cmd;
mod error;
mod frog_cmd;
mod gripper_cmd;
mod inhand_cmd;
mod mesh_cmd;
mod plan_cmd;
mod progress;
mod quality_cmd;
mod select_cmd;
mod serve_cmd;
mod simulate_cmd;
mod values;
mod view_cmd;

use clap::{Parser, Subcommand};
use error::{CliError, exit_code};

#[derive(Parser)]
#[command(
    name = "graspkit",
    version,
    about = "Robot grasp analysis: object meshes, contacts and the Ferrari-Canny grasp quality",
    long_about = "Robot grasp analysis: object meshes, contacts and the Ferrari-Canny grasp quality.\n\n\
        Units are SI (metres, radians, newtons). Results go to stdout (JSON with --json), \
        messages to stderr. Exit codes: 0 success, 2 bad input or usage, 1 internal failure.",
    after_help = "Examples:\n  graspkit mesh make bottle -o bottle.stl\n  graspkit mesh info bottle.stl\n  graspkit quality contacts.json --json\n  graspkit gripper list\n  graspkit grasp eval --object box.stl --gripper robotiq-2f85 --pose pose.json --close"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Largest file any command reads (bytes; K, M, G suffixes), default 128M or
    /// $GRASPKIT_MAX_FILE_BYTES.
    #[arg(long, global = true, value_name = "SIZE", value_parser = values::byte_size)]
    max_file_size: Option<u64>,
}

#[derive(Subcommand)]
enum Command {
    /// Inspect, validate and generate object meshes.
    #[command(subcommand)]
    Mesh(mesh_cmd::MeshCommand),
    /// Score a grasp given as contacts: force closure, Ferrari-Canny epsilon, GWS volume.
    Quality(quality_cmd::QualityArgs),
    /// Built-in grippers: list them, show their model.
    #[command(subcommand)]
    Gripper(gripper_cmd::GripperCommand),
    /// Evaluate a gripper pose on an object: close the hand, contacts, quality.
    #[command(subcommand)]
    Grasp(gripper_cmd::GraspCommand),
    /// Plan grasps for an object: SA over eigengrasps, normal-constrained or antipodal.
    Plan(Box<plan_cmd::PlanArgs>),
    /// The grasp database: import, export, list and review grasps.
    #[command(subcommand)]
    Db(db_cmd::DbCommand),
    /// Pick the best reachable, collision-free stored grasp for an object seen at a pose.
    Select(select_cmd::SelectArgs),
    /// Serve selection over HTTP/JSON (POST /select, GET /objects, GET /health).
    Serve(serve_cmd::ServeArgs),
    /// Look at grasps in a web page and review them: accept, reject, compare, replay.
    View(view_cmd::ViewArgs),
    /// Design a modular gripper: add modules until a grasp reaches the desired quality.
    Design(design_cmd::DesignArgs),
    /// Physics validation of grasps (rapier3d): close, lift, shake, hold.
    #[command(subcommand)]
    Simulate(simulate_cmd::SimulateCommand),
    /// In-hand manipulation with belt fingers (BOP): primitives, capability, planning.
    #[command(subcommand)]
    Inhand(inhand_cmd::InhandCommand),
    /// The FROG soft gripper: flexure torsion data and its viscoelastic model.
    #[command(subcommand)]
    Frog(frog_cmd::FrogCommand),
}

impl Command {
    /// The worker threads the command asked for (None: all cores).
    fn threads(&self) -> Option<usize> {
        match self {
            Command::Plan(a) => a.threads,
            Command::Design(a) => a.threads,
            Command::Simulate(simulate_cmd::SimulateCommand::Lift(a)) => a.threads,
            _ => None,
        }
    }

    fn run(self) -> Result<(), CliError> {
        match self {
            Command::Mesh(cmd) => mesh_cmd::run(cmd),
            Command::Quality(args) => quality_cmd::run(args),
            Command::Gripper(cmd) => gripper_cmd::run_gripper(cmd),
            Command::Grasp(cmd) => gripper_cmd::run_grasp(cmd),
            Command::Plan(args) => plan_cmd::run(*args),
            Command::Db(cmd) => db_cmd::run(cmd),
            Command::Select(args) => select_cmd::run(args),
            Command::Serve(args) => serve_cmd::serve(args),
            Command::View(args) => view_cmd::run(args),
            Command::Design(args) => design_cmd::run(args),
            Command::Simulate(cmd) => simulate_cmd::run(cmd),
            Command::Inhand(cmd) => inhand_cmd::run(cmd),
            Command::Frog(cmd) => frog_cmd::run(cmd),
        }
    }
}

fn main() {
    let cli = Cli::parse();
    if let Some(n) = cli.max_file_size {
        graspkit::set_max_file_bytes(n);
    }
    let command = cli.command;
    // The library runs on the caller's rayon pool: --threads sizes it here.
    let result = match command.threads() {
        Some(n) => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
            Ok(pool) => pool.install(|| command.run()),
            Err(e) => Err(graspkit::Error::new(
                graspkit::ErrorKind::Internal,
                format!("cannot start {n} worker threads: {e}"),
            )
            .into()),
        },
        None => command.run(),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(exit_code(&e));
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::{CommandFactory, Parser};

    /// Every `graspkit ...` command of every command's examples (lines ending in `\\`
    /// continued; a `#` comment, the shell's `&&`, `>` and `|` end a command).
    fn examples(cmd: &clap::Command, out: &mut Vec<String>) {
        if let Some(help) = cmd.get_after_help() {
            let text = help.to_string().replace("\\\n", " ");
            for line in text.lines() {
                let line = line.split(" #").next().unwrap_or("");
                for part in line.trim().split("&&") {
                    let part = part.split(['>', '|']).next().unwrap_or("").trim();
                    if part.starts_with("graspkit ") && !part.contains("...") {
                        out.push(part.to_string());
                    }
                }
            }
        }
        for sub in cmd.get_subcommands() {
            examples(sub, out);
        }
    }

    /// A command line split into words as a shell would, quotes removed.
    fn words(line: &str) -> Vec<String> {
        let (mut out, mut word, mut quote) = (Vec::new(), String::new(), None);
        for c in line.chars() {
            match (quote, c) {
                (Some(q), c) if c == q => quote = None,
                (None, '"' | '\'') => quote = Some(c),
                (None, ' ') => {
                    if !word.is_empty() {
                        out.push(std::mem::take(&mut word));
                    }
                }
                _ => word.push(c),
            }
        }
        if !word.is_empty() {
            out.push(word);
        }
        out
    }

    #[test]
    fn every_example_in_the_help_parses() {
        let mut lines = Vec::new();
        examples(&Cli::command(), &mut lines);
        assert!(lines.len() > 40, "only {} examples found", lines.len());
        let failures: Vec<String> = lines
            .iter()
            .filter_map(|line| {
                let e = Cli::try_parse_from(words(line)).err()?;
                Some(format!("{line}\n  {e}"))
            })
            .collect();
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }
}
