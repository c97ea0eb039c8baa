//! `graspkit frog`: the FROG soft gripper (docs/frog.md). So far its flexures: torsion-test
//! data and the viscoelastic model's fit.

use crate::error::{CliResult, emit, print_report};
use crate::values::{non_negative, positive};
use clap::{Args, Subcommand};
use graspkit::frog::{
    ChirpSpec, FitOptions, FlexureDataRequest, FlexureFitRequest, MaxwellModel, flexure_data,
    flexure_fit, read_record, write_record,
};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum FrogCommand {
    /// Write a simulated torsion test of a flexure: the thesis's chirp on the reference
    /// flexure, with sensor noise, as CSV t,angle,torque (s, rad, N·m).
    FlexureData(FlexureDataArgs),
    /// Fit a Generalized Maxwell model to a torsion-test CSV and check it as the thesis does
    /// (step to 45°, relaxation after a ramp to 40°, the soft grasp's force increase).
    FlexureFit(FlexureFitArgs),
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit frog flexure-data -o chirp.csv
  graspkit frog flexure-data -o clean.csv --noise 0 --duration 1800")]
pub struct FlexureDataArgs {
    #[arg(short, long, value_name = "FILE.csv")]
    pub output: PathBuf,
    /// Torque sensor noise (standard deviation), N·m.
    #[arg(long, default_value_t = 3.5e-3, value_parser = non_negative)]
    pub noise: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length of the chirp, s.
    #[arg(long, default_value_t = ChirpSpec::default().duration, value_parser = positive)]
    pub duration: f64,
    /// Sample period, s.
    #[arg(long, default_value_t = ChirpSpec::default().dt, value_parser = positive)]
    pub dt: f64,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit frog flexure-data -o chirp.csv && graspkit frog flexure-fit --data chirp.csv --compare-reference
  graspkit frog flexure-fit --data my_flexure.csv --order 3 --json

The CSV has a header t,angle,torque and a row per sample (s from 0 at a constant step,
rad, N·m). The fit is variable projection: non-negative stiffnesses by least squares for
given time constants, Levenberg-Marquardt on their logarithms.")]
pub struct FlexureFitArgs {
    #[arg(long, value_name = "FILE.csv")]
    pub data: PathBuf,
    /// Maxwell branches (as many poles and zeros).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u8).range(1..=12))]
    pub order: u8,
    /// Compare with the reference flexure `flexure-data` simulates.
    #[arg(long)]
    pub compare_reference: bool,
    /// Soft grasp tension margin ε, N.
    #[arg(long, default_value_t = 0.1, value_parser = positive)]
    pub epsilon: f64,
    /// Write the fitted model as JSON.
    #[arg(long, value_name = "FILE.json")]
    pub model_out: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: FrogCommand) -> CliResult {
    match cmd {
        FrogCommand::FlexureData(a) => {
            let req = FlexureDataRequest {
                chirp: ChirpSpec {
                    duration: a.duration,
                    dt: a.dt,
                    ..ChirpSpec::default()
                },
                noise: a.noise,
                seed: a.seed,
                ..FlexureDataRequest::default()
            };
            let record = flexure_data(&req)?;
            write_record(&record, &a.output)?;
            emit(&format!(
                "wrote {} ({} samples every {} s)\n",
                a.output.display(),
                record.angle.len(),
                record.dt
            ))
        }
        FrogCommand::FlexureFit(a) => {
            let record = read_record(&a.data)?;
            let req = FlexureFitRequest {
                fit: FitOptions {
                    order: a.order.into(),
                    ..FitOptions::default()
                },
                reference: a.compare_reference.then(MaxwellModel::frog_reference),
                epsilon: a.epsilon,
                ..FlexureFitRequest::default()
            };
            let report = flexure_fit(&record, &req)?;
            if let Some(path) = &a.model_out {
                graspkit::frog::write_model(&report.model, path)?;
            }
            print_report(a.json, &report)
        }
    }
}
