//! A FROG grasp in simulation (thesis §4.1.2–4.1.3, `graspkit frog grasp`): the spool
//! winds in at 3.1 rad/s with the tension capped as the mode says (hard: f_max = 10 N;
//! soft: f_nc(p) + c + ε from a calibration), the object held where it is. The report
//! has what the real gripper measures (cable position, tension and the cable stiffness
//! k(p) = δf/δp with its maximum) and what only a simulation knows (which links touch,
//! with what force, and so the grasp's type).
//!
//! Frames: O the object's mesh frame, gravity along −z of O; by default the hand comes
//! from above (palm over the object's centre, fingers along −z of O). SI units.

use super::calibrate::{CalibrateRequest, Calibration, calibrate, from_above};
use crate::error::{Error, Result};
use crate::gripper::{GripperRef, resolve_gripper};
use crate::simulate::TrajectoryFile;
use crate::simulate::{SimObjectSpec, sim_object};
use graspkit_gripper::{Gripper, JointKind};
use graspkit_simulation::cable_close::{CableCloseOptions, CableSample, TensionLimit, cable_close};
use graspkit_spatial::{Pose, PoseJson};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Soft mode's offset c over f_nc(p), N ("c = 0.3 works well").
pub const SOFT_OFFSET: f64 = 0.3;
/// Hard mode's tension, N (the design tension).
pub const HARD_TENSION: f64 = 10.0;

/// FROG's grasp modes (§4.1.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspMode {
    /// f(p) = f_max: the strongest grasp.
    Hard,
    /// f(p) = f_nc(p) + c + ε: barely more than closing needs.
    Soft,
}

impl GraspMode {
    pub const ALL: [GraspMode; 2] = [GraspMode::Hard, GraspMode::Soft];
}

/// `graspkit frog grasp`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrogGraspRequest {
    pub object: SimObjectSpec,
    pub gripper: GripperRef,
    pub mode: GraspMode,
    /// Soft mode's ε over f_nc(p) + c, N.
    pub epsilon: f64,
    /// Soft mode's c, N.
    pub offset: f64,
    /// Hard mode's f_max, N.
    pub max_tension: f64,
    /// rad/s.
    pub spool_speed: f64,
    /// The palm's height above the object's centre (its bounding box's), m; None: the
    /// grasp frame's (the centre at mid-finger).
    pub depth: Option<f64>,
    /// `X_OG` instead of from above.
    pub pose: Option<PoseJson>,
    /// Soft mode's f_nc (None: calibrated now, with the defaults of `frog calibrate`).
    pub calibration: Option<Calibration>,
    /// Longest close, s.
    pub duration: f64,
    /// Seconds the grasp is held at the motor's cap after the close before the contacts
    /// are read.
    pub hold: f64,
    /// Viscoelastic flexures of this model's shape, scaled to each flexure's stiffness
    /// (None: linear springs; §4.1.4).
    pub flexures: Option<graspkit_frog::MaxwellModel>,
    /// Write the run here: object and link poses over time, `.json` or `.glb`.
    pub record: Option<PathBuf>,
    /// Write the traces here as CSV `time,position,tension,limit,stiffness`.
    pub trace: Option<PathBuf>,
}

impl FrogGraspRequest {
    /// A hard grasp of `object` by the built-in FROG from above.
    pub fn new(object: impl Into<PathBuf>) -> FrogGraspRequest {
        FrogGraspRequest {
            object: SimObjectSpec::new(object),
            gripper: GripperRef::named("frog"),
            mode: GraspMode::Hard,
            epsilon: 0.1,
            offset: SOFT_OFFSET,
            max_tension: HARD_TENSION,
            spool_speed: super::SPOOL_SPEED,
            depth: None,
            pose: None,
            calibration: None,
            duration: 30.0,
            hold: 0.0,
            flexures: None,
            record: None,
            trace: None,
        }
    }
}

/// Which links of a finger touch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspType {
    /// Nothing touches.
    None,
    /// Only proximal links (the thesis's "proximal").
    Proximal,
    /// Only distal links.
    Distal,
    /// Proximal and distal links.
    Both,
}

/// One link touching the object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinkContact {
    pub link: String,
    /// Which finger (0-based, in the gripper's order).
    pub finger: usize,
    /// Moving joints between the palm and this link: 1 proximal, 2 distal.
    pub segment: usize,
    /// Normal force, N.
    pub force: f64,
}

/// A finger's contacts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FingerContacts {
    pub finger: usize,
    /// Normal forces on its proximal and distal links, N.
    pub proximal: f64,
    pub distal: f64,
    pub kind: GraspType,
}

/// One sample of the traces.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TracePoint {
    /// s.
    pub time: f64,
    /// Cable wound in at the spool, m.
    pub position: f64,
    /// Cable taken in by the hand, m (the spool's position less the cable's stretch).
    pub excursion: f64,
    /// Spool tension, N.
    pub tension: f64,
    /// Tension limit f(p), N.
    pub limit: f64,
    /// Cable stiffness at the spool δf/δp, N/m (None while the spool stands).
    pub stiffness: Option<f64>,
    /// The fingers' stiffness at the cable δf/δe, N/m: what the spool would measure with
    /// an inextensible cable (None while the spool stands).
    pub finger_stiffness: Option<f64>,
}

/// What `graspkit frog grasp` did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrogGraspReport {
    pub gripper: String,
    pub object: String,
    pub mode: GraspMode,
    /// Soft mode's ε, N (None in hard mode).
    pub epsilon: Option<f64>,
    pub X_OG: PoseJson,
    /// Whether the close ended with the motor at its limit and the spool still (else it
    /// ran out of time).
    pub settled: bool,
    /// Simulated time, s.
    pub time: f64,
    /// The spool's final position (m) and tension (N).
    pub position: f64,
    pub tension: f64,
    /// The largest cable stiffness of the close, N/m, and the position it was seen at.
    pub max_stiffness: f64,
    pub max_stiffness_at: f64,
    /// The largest finger stiffness δf/δe of the close (see [`traces`]), N/m, and the
    /// spool position it was seen at: what the grasp-type classifier reads.
    pub max_finger_stiffness: f64,
    pub max_finger_stiffness_at: f64,
    /// The type the contacts make: the fingers' most common (ties: the stiffer type).
    pub grasp_type: GraspType,
    pub fingers: Vec<FingerContacts>,
    pub contacts: Vec<LinkContact>,
    /// Sum of the normal forces, N (after the hold).
    pub total_force: f64,
    /// The same when the close ended, before the hold, N.
    pub closed_force: f64,
    /// Seconds held after the close.
    pub hold: f64,
    pub trace: Vec<TracePoint>,
    /// Where the run and the traces were written.
    pub recorded: Option<String>,
    pub traced: Option<String>,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// The request's numbers, and its tensions and calibration against the gripper `g`.
fn check(req: &FrogGraspRequest, g: &Gripper) -> Result<()> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if !(positive(req.epsilon) || req.mode == GraspMode::Hard) {
        return Err(Error::bad_input("epsilon must be a positive tension (N)"));
    }
    if !(positive(req.max_tension)
        && positive(req.spool_speed)
        && req.offset.is_finite()
        && req.offset >= 0.0)
    {
        return Err(Error::bad_input(
            "max tension and spool speed must be positive, the offset not negative",
        ));
    }
    if let Some(t) = g.tendon()
        && req.mode == GraspMode::Hard
        && req.max_tension > t.max_tension
    {
        return Err(Error::bad_input(format!(
            "max tension {} N is above {}'s motor limit of {} N",
            req.max_tension,
            g.name(),
            t.max_tension
        )));
    }
    if let Some(t) = g.tendon()
        && req.mode == GraspMode::Soft
        && req.offset + req.epsilon >= t.max_tension
    {
        return Err(Error::bad_input(format!(
            "soft mode's c + epsilon ({} N) must stay below {}'s motor limit of {} N (use --mode hard)",
            req.offset + req.epsilon,
            g.name(),
            t.max_tension
        )));
    }
    if let Some(c) = &req.calibration
        && c.gripper != g.name()
    {
        return Err(Error::bad_input(format!(
            "the calibration is {}'s, not {}'s: calibrate this gripper (graspkit frog calibrate --gripper …)",
            c.gripper,
            g.name()
        )));
    }
    Ok(())
}

/// What a close of a [`FrogGraspRequest`] starts from: the gripper, the object, the
/// hand's pose, the motor's cap and the simulator's options.
pub(crate) struct CloseSetup {
    pub g: Gripper,
    pub mesh: graspkit_geometry::Mesh,
    pub body: graspkit_simulation::SimObject,
    pub X_OG: Pose,
    pub limit: TensionLimit,
    pub options: CableCloseOptions,
}

/// Checks `req` and sets its close up; without a pose or depth the palm is
/// `default_depth(g, half height of the object's box)` above the box's centre.
pub(crate) fn close_setup(
    req: &FrogGraspRequest,
    default_depth: &dyn Fn(&Gripper, f64) -> f64,
) -> Result<CloseSetup> {
    crate::simulate::check_record(req.record.as_deref())?;
    let g = resolve_gripper(&req.gripper)?;
    check(req, &g)?;
    let (mesh, body) = sim_object(&req.object)?;
    let X_OG = match (&req.pose, req.depth) {
        (Some(p), _) => Pose::try_from(*p).map_err(|e| Error::bad_input(format!("pose: {e}")))?,
        (None, depth) => {
            let (lo, hi) = mesh.bounding_box();
            let depth = depth.unwrap_or_else(|| default_depth(&g, 0.5 * (hi.z - lo.z)));
            if !depth.is_finite() || depth.abs() > 10.0 {
                return Err(Error::bad_input("depth must be finite, within 10 m"));
            }
            from_above(&g, (lo + hi) * 0.5, depth, graspkit_spatial::Vec3::ZERO)
        }
    };
    let limit = match req.mode {
        GraspMode::Hard => TensionLimit::Constant(req.max_tension),
        GraspMode::Soft => {
            let c = match &req.calibration {
                Some(c) => c.clone(),
                None => calibrate(&CalibrateRequest {
                    gripper: req.gripper.clone(),
                    spool_speed: req.spool_speed,
                    flexures: req.flexures.clone(),
                    ..CalibrateRequest::default()
                })?,
            };
            TensionLimit::Table {
                position: c.position,
                tension: c.tension,
                offset: req.offset + req.epsilon,
            }
        }
    };
    let mut options = CableCloseOptions {
        spool_speed: req.spool_speed,
        duration: req.duration,
        limit: limit.clone(),
        record_every: req.record.is_some().then_some(8),
        hold: req.hold,
        viscoelastic: super::calibrate::viscoelastic(req.flexures.as_ref())?,
        ..super::calibrate::close_options()
    };
    options.settings.mu = req.object.mu;
    Ok(CloseSetup {
        g,
        mesh,
        body,
        X_OG,
        limit,
        options,
    })
}

/// `graspkit frog grasp`.
pub fn grasp(req: &FrogGraspRequest) -> Result<FrogGraspReport> {
    let start = std::time::Instant::now();
    let CloseSetup {
        g,
        mesh,
        body,
        X_OG,
        limit,
        options,
    } = close_setup(req, &|g, _| g.X_EG().translation.z)?;
    let out = cable_close(&g, &body, &X_OG, &options)?;
    let trace = traces(
        &out.samples,
        &limit,
        req.spool_speed * g.tendon().map_or(0.0, |t| t.spool_radius),
    );
    let largest = |k: fn(&TracePoint) -> Option<f64>| {
        trace
            .iter()
            .filter_map(|t| k(t).map(|k| (k, t.position)))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    };
    let (max_stiffness, max_stiffness_at) = largest(|t| t.stiffness);
    let (max_finger_stiffness, max_finger_stiffness_at) = largest(|t| t.finger_stiffness);
    let contacts = link_contacts(&g, &out.contacts);
    let fingers = finger_contacts(&contacts);
    let last = out.samples.last().copied();
    if let Some(path) = &req.record {
        TrajectoryFile::run(&req.object, &g, out.trajectory).write(path, &g, &mesh)?;
    }
    if let Some(path) = &req.trace {
        write_trace(&trace, path)?;
    }
    Ok(FrogGraspReport {
        gripper: g.name().to_string(),
        object: req.object.object.display().to_string(),
        mode: req.mode,
        epsilon: (req.mode == GraspMode::Soft).then_some(req.epsilon),
        X_OG: X_OG.into(),
        settled: out.settled,
        time: out.steps as f64 * options.settings.dt,
        position: last.map_or(0.0, |s| s.position),
        tension: last.map_or(0.0, |s| s.tension),
        max_stiffness,
        max_stiffness_at,
        max_finger_stiffness,
        max_finger_stiffness_at,
        grasp_type: grasp_type(&fingers),
        total_force: contacts.iter().map(|c| c.force).fold(0.0, |a, b| a + b),
        closed_force: out.closed_contacts.iter().map(|c| c.1.max(0.0)).sum(),
        hold: req.hold,
        fingers,
        contacts,
        trace,
        recorded: req.record.as_ref().map(|p| p.display().to_string()),
        traced: req.trace.as_ref().map(|p| p.display().to_string()),
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Writes the traces as CSV `time,position,excursion,tension,limit,stiffness,
/// finger_stiffness` (s, m, m, N, N, N/m, N/m; the stiffnesses empty where the spool
/// stood), atomically.
pub fn write_trace(trace: &[TracePoint], path: &Path) -> Result<()> {
    let mut csv =
        String::from("time,position,excursion,tension,limit,stiffness,finger_stiffness\n");
    let opt = |k: Option<f64>| k.map(|k| format!("{k:.6}")).unwrap_or_default();
    for t in trace {
        csv += &format!(
            "{:.6},{:.7},{:.7},{:.6},{:.6},{},{}\n",
            t.time,
            t.position,
            t.excursion,
            t.tension,
            t.limit,
            opt(t.stiffness),
            opt(t.finger_stiffness)
        );
    }
    crate::error::write_file(path, csv.as_bytes())
}

/// Cable travel over which the stiffness is differentiated, m: finer, and the tension's
/// solver noise dominates the slope.
const STIFFNESS_BASE: f64 = 5.0e-4;
/// Time constant of the low-pass filter on the tension before it is differentiated, s.
const TENSION_FILTER: f64 = 0.05;

/// The samples with their limit and two stiffnesses: δf/δp over the spool's position, as
/// the motor sees it, and δf/δe over the hand's excursion e (the cable the fingers took
/// in), which is what δf/δp would be with an inextensible cable: the simulated cable is a
/// 400 N/m spring for numerical reasons (see `graspkit_simulation::tendon`), a real
/// braided line ≈ 40 kN/m, so only the second tells how stiff the fingers are. Each is
/// the slope of the low-passed tension over the last [`STIFFNESS_BASE`] of travel, while
/// the spool winds at least half its `speed` (m/s of cable; None else: a spool held at
/// its limit has no stiffness to measure).
pub fn traces(samples: &[CableSample], limit: &TensionLimit, speed: f64) -> Vec<TracePoint> {
    let filtered = low_pass(samples);
    let spool = slopes(samples, &filtered, speed, |s| s.position);
    let fingers = slopes(samples, &filtered, speed, |s| s.excursion);
    samples
        .iter()
        .zip(spool.into_iter().zip(fingers))
        .map(|(s, (stiffness, finger_stiffness))| TracePoint {
            time: s.time,
            position: s.position,
            excursion: s.excursion,
            tension: s.tension,
            limit: limit.at(s.position),
            stiffness,
            finger_stiffness,
        })
        .collect()
}

/// The spool tension through a first-order low-pass of [`TENSION_FILTER`].
fn low_pass(samples: &[CableSample]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(samples.len());
    for (i, s) in samples.iter().enumerate() {
        let f = match (out.last(), i.checked_sub(1).map(|j| samples[j].time)) {
            (Some(&prev), Some(t0)) => {
                let a = (s.time - t0) / (TENSION_FILTER + s.time - t0);
                prev + a * (s.tension - prev)
            }
            _ => s.tension,
        };
        out.push(f);
    }
    out
}

/// δf/δx of the `filtered` tension over the travel `x` (m) of each sample, while the
/// spool winds (see [`traces`]).
fn slopes(
    samples: &[CableSample],
    filtered: &[f64],
    speed: f64,
    x: impl Fn(&CableSample) -> f64,
) -> Vec<Option<f64>> {
    let mut back = 0;
    (0..samples.len())
        .map(|i| {
            let s = &samples[i];
            while back + 1 < i && x(s) - x(&samples[back + 1]) >= STIFFNESS_BASE {
                back += 1;
            }
            let dx = x(s) - x(&samples[back]);
            let dp = s.position - samples[back].position;
            let winding = dp >= 0.5 * speed * (s.time - samples[back].time);
            (dx >= STIFFNESS_BASE && winding).then(|| (filtered[i] - filtered[back]) / dx)
        })
        .collect()
}

/// Each touching link with its finger and segment: a finger is a chain off the palm, the
/// segment the number of moving joints between the palm and the link.
pub(crate) fn link_contacts(g: &Gripper, contacts: &[(usize, f64)]) -> Vec<LinkContact> {
    let fingers: Vec<usize> = g
        .joints()
        .iter()
        .filter(|j| j.parent == 0)
        .map(|j| j.child)
        .collect();
    contacts
        .iter()
        .filter(|(_, f)| *f > 0.0)
        .filter_map(|&(link, force)| {
            let (mut l, mut segment) = (link, 0);
            while let Some(j) = g.parent_joint(l) {
                if g.joints()[j].parent == 0 {
                    break;
                }
                if g.joints()[j].kind != JointKind::Fixed {
                    segment += 1;
                }
                l = g.joints()[j].parent;
            }
            let finger = fingers.iter().position(|&f| f == l)?;
            Some(LinkContact {
                link: g.links()[link].name.clone(),
                finger,
                segment,
                force,
            })
        })
        .collect()
}

pub(crate) fn finger_contacts(contacts: &[LinkContact]) -> Vec<FingerContacts> {
    let n = contacts.iter().map(|c| c.finger + 1).max().unwrap_or(0);
    (0..n)
        .map(|finger| {
            let sum = |seg: usize| {
                contacts
                    .iter()
                    .filter(|c| {
                        c.finger == finger && (c.segment == seg || (seg == 2 && c.segment > 2))
                    })
                    .map(|c| c.force)
                    .fold(0.0, |a, b| a + b)
            };
            let (proximal, distal) = (sum(1), sum(2));
            let kind = match (proximal > 0.0, distal > 0.0) {
                (false, false) => GraspType::None,
                (true, false) => GraspType::Proximal,
                (false, true) => GraspType::Distal,
                (true, true) => GraspType::Both,
            };
            FingerContacts {
                finger,
                proximal,
                distal,
                kind,
            }
        })
        .collect()
}

/// The most common type among the touching fingers; ties go to the stiffer type.
pub(crate) fn grasp_type(fingers: &[FingerContacts]) -> GraspType {
    let count = |t: GraspType| fingers.iter().filter(|f| f.kind == t).count();
    [GraspType::Both, GraspType::Distal, GraspType::Proximal]
        .into_iter()
        .filter(|&t| count(t) > 0)
        .max_by_key(|&t| count(t))
        .unwrap_or(GraspType::None)
}
