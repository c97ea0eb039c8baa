//! `graspkit frog`: the FROG soft gripper (docs/frog.md): its cable-driven grasps in
//! simulation (calibration, soft and hard mode) and its flexures (torsion-test data and
//! the viscoelastic model's fit).

use crate::error::{CliResult, emit, print_report};
use crate::simulate_cmd::SimObjectArgs;
use crate::values::named;
use crate::values::{non_negative, number, positive};
use clap::{Args, Subcommand};
use graspkit::frog::{
    CalibrateRequest, Calibration, ChirpSpec, FitOptions, FlexureDataRequest, FlexureFitRequest,
    FrogGraspRequest, FrogPullRequest, GraspMode, MaxwellModel, calibrate, flexure_data,
    flexure_fit, grasp, pull, read_model, read_record, write_record,
};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum FrogCommand {
    /// Calibrate soft mode's f_nc(p): the cable tension that keeps the hand closing with
    /// nothing in it, averaged over contact-free closes in simulation.
    Calibrate(CalibrateArgs),
    /// Close FROG on an object in simulation, in soft or hard mode: tension and cable
    /// stiffness traces, the contacts and the grasp type.
    Grasp(GraspArgs),
    /// Grasp an object in simulation, then pull it out at 1 mm/s as the thesis's tension
    /// tester did: holding force against extension per mode, as CSV and an SVG plot.
    Pull(PullArgs),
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

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit frog calibrate -o frog.calibration.json
  graspkit frog calibrate --trials 3 --json

Each trial closes the hand with the fingers pointing down, tilted at random by up to
--tilt, spooling at 3.1 rad/s with no tension limit until the fingers stop at their range;
the tension (with the motor's current-sense noise) is averaged on a 1 mm grid of cable
positions. Also reported: how much f_nc changes with the fingers sideways or up, which the
soft mode's offset c = 0.3 N must cover.")]
pub struct CalibrateArgs {
    /// A tendon-driven gripper: built-in name or a .urdf file.
    #[arg(long, default_value = "frog")]
    pub gripper: String,
    /// Grasp-metadata sidecar of a URDF gripper (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u16).range(1..=100))]
    pub trials: u16,
    /// Largest tilt of a trial's hand from pointing down, degrees.
    #[arg(long, default_value_t = 5.0, value_parser = non_negative)]
    pub tilt: f64,
    /// Tension sensor noise (standard deviation), N.
    #[arg(long, default_value_t = 0.02, value_parser = non_negative)]
    pub noise: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Viscoelastic flexures: a model from `frog flexure-fit --model-out`, or `reference`.
    #[arg(long, value_name = "FILE.json|reference")]
    pub flexure_model: Option<PathBuf>,
    /// Write the calibration (JSON) for `frog grasp --calibration`.
    #[arg(short, long, value_name = "FILE.json")]
    pub output: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.035 -o ball.stl
  graspkit frog grasp --object ball.stl --mode hard --trace hard.csv
  graspkit frog grasp --object ball.stl --mode soft --epsilon 0.2 --calibration frog.calibration.json
  graspkit frog grasp --object ball.stl --depth 0.09 --record close.glb --json
  graspkit frog grasp --object ball.stl --mode soft --flexure-model reference --hold 100

The hand comes from above: palm over the centre of the object's bounding box, --depth m
above it, fingers down (gravity along -z of the mesh); the object is held still. The spool
winds in at 3.1 rad/s with the tension capped at 10 N (hard) or at f_nc(p) + c + eps
(soft; f_nc from --calibration or calibrated first). The close ends when the motor has
been at its cap with the spool still for 0.3 s. The grasp type comes from the links that
touch: proximal, distal or both.")]
pub struct GraspArgs {
    #[command(flatten)]
    pub close: CloseArgs,
    #[arg(long, value_parser = named(&GraspMode::ALL), default_value = "hard")]
    pub mode: GraspMode,
    /// The palm's height above the object's centre, m (default: the grasp frame's, the
    /// centre at mid-finger).
    #[arg(long, value_parser = number)]
    pub depth: Option<f64>,
    /// Hold the grasp this many seconds at the motor's cap before reading the contacts
    /// (with --flexure-model: the flexures relax meanwhile).
    #[arg(long, default_value_t = 0.0, value_parser = non_negative)]
    pub hold: f64,
    /// Write the traces as CSV time,position,excursion,tension,limit,stiffness,finger_stiffness.
    #[arg(long, value_name = "FILE.csv")]
    pub trace: Option<PathBuf>,
    /// Write the run (JSON poses over time, or an animated .glb).
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

/// How FROG closes: the object, the gripper and the motor's tensions.
#[derive(Args)]
pub struct CloseArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    #[arg(long, default_value = "frog")]
    pub gripper: String,
    /// Soft mode's tension over f_nc(p) + c, N.
    #[arg(long, default_value_t = 0.1, value_parser = positive)]
    pub epsilon: f64,
    /// Soft mode's offset c, N.
    #[arg(long, default_value_t = graspkit::frog::SOFT_OFFSET, value_parser = non_negative)]
    pub offset: f64,
    /// Hard mode's tension, N.
    #[arg(long, default_value_t = graspkit::frog::HARD_TENSION, value_parser = positive)]
    pub max_tension: f64,
    /// A calibration from `frog calibrate` (soft mode).
    #[arg(long, value_name = "FILE.json")]
    pub calibration: Option<PathBuf>,
    /// Longest close, s.
    #[arg(long, default_value_t = 30.0, value_parser = positive)]
    pub duration: f64,
    /// Viscoelastic flexures: a model from `frog flexure-fit --model-out`, or `reference`
    /// (default: linear springs).
    #[arg(long, value_name = "FILE.json|reference")]
    pub flexure_model: Option<PathBuf>,
}

impl CloseArgs {
    fn request(&self) -> CliResult<FrogGraspRequest> {
        let mut req = FrogGraspRequest::new(&self.target.object);
        req.object = self.target.spec();
        req.gripper = self.target.gripper(&self.gripper);
        req.epsilon = self.epsilon;
        req.offset = self.offset;
        req.max_tension = self.max_tension;
        req.duration = self.duration;
        req.calibration = self
            .calibration
            .as_deref()
            .map(Calibration::read)
            .transpose()?;
        req.flexures = self.flexure_model.as_deref().map(read_model).transpose()?;
        Ok(req)
    }
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.035 -o ball.stl
  graspkit frog pull --object ball.stl --csv ball.csv --plot ball.svg
  graspkit frog pull --object ball.stl --mode soft --epsilon 0.1 --speed 0.005 --json

Each mode grasps the object held still, its top --gap under the palm (or the palm --depth
above its centre), then a tension tester pulls it out along the approach axis at --speed
while the motor keeps its cap (10 N hard, f_nc(p) + c + eps soft); the force is recorded
against the object's travel until it leaves the hand or passes --max-force. The object's
weight is carried by the tester; friction is --mu (the thesis assumes 1.0).")]
pub struct PullArgs {
    #[command(flatten)]
    pub close: CloseArgs,
    /// Modes to pull in, in order (repeat or comma-separate).
    #[arg(long = "mode", value_parser = named(&GraspMode::ALL), value_delimiter = ',', default_value = "hard,soft")]
    pub modes: Vec<GraspMode>,
    /// The object's top under the palm before the close, m.
    #[arg(long, default_value_t = graspkit::frog::DEFAULT_GAP, value_parser = non_negative)]
    pub gap: f64,
    /// The palm's height above the object's centre, m (instead of --gap).
    #[arg(long, value_parser = number, conflicts_with = "gap")]
    pub depth: Option<f64>,
    /// Pull speed, m/s.
    #[arg(long, default_value_t = 1.0e-3, value_parser = positive)]
    pub speed: f64,
    /// Stop once the force passes this, N.
    #[arg(long, default_value_t = 250.0, value_parser = positive)]
    pub max_force: f64,
    /// Longest pull, m.
    #[arg(long, default_value_t = 0.2, value_parser = positive)]
    pub max_extension: f64,
    /// Write the curves as CSV mode,time,extension,force,tension,links.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Plot the curves as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: FrogCommand) -> CliResult {
    match cmd {
        FrogCommand::Calibrate(a) => {
            let req = CalibrateRequest {
                gripper: graspkit::GripperRef {
                    name: a.gripper,
                    sidecar: a.sidecar,
                },
                trials: a.trials.into(),
                tilt_deg: a.tilt,
                noise: a.noise,
                seed: a.seed,
                flexures: a.flexure_model.as_deref().map(read_model).transpose()?,
                ..CalibrateRequest::default()
            };
            let c = calibrate(&req)?;
            if let Some(path) = &a.output {
                c.write(path)?;
            }
            print_report(a.json, &c)
        }
        FrogCommand::Grasp(a) => {
            let mut req = a.close.request()?;
            req.mode = a.mode;
            req.depth = a.depth;
            req.hold = a.hold;
            req.trace = a.trace;
            req.record = a.record;
            print_report(a.json, &grasp(&req)?)
        }
        FrogCommand::Pull(a) => {
            let mut req = FrogPullRequest::new(&a.close.target.object);
            req.grasp = a.close.request()?;
            req.grasp.depth = a.depth;
            req.modes = a.modes;
            req.gap = a.gap;
            req.speed = a.speed;
            req.max_force = a.max_force;
            req.max_extension = a.max_extension;
            req.csv = a.csv;
            req.plot = a.plot;
            print_report(a.json, &pull(&req)?)
        }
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
