//! What a grasp synthesis run is asked to do, as one value: the request `graspkit plan`'s
//! flags build and the launch file of the pipeline paper (§4.1: object, gripper, ε
//! threshold, iterations, SA tuning, relevance thresholds) holds — `plan --config
//! plan.yaml`, flags overriding the file. The schema is in `docs/plan-config.md`; the
//! effective request of a run ([`PlanRequest::effective`], `plan --print-config`) repeats it
//! exactly.
//!
//! Units: metres, kilograms, seconds, newtons; angles in radians except where a field's name
//! says `_degrees`.

use crate::error::{Error, Result, read_text};
use crate::gripper::{GripperRef, resolve_gripper};
use crate::planners::PlannerName;
use crate::quality::{MAX_TORQUE_SCALE, check_friction};
use graspkit_grasp_file::Syntax;
use graspkit_gripper::Gripper;
use graspkit_planner::Rank;
use graspkit_planner::annealing::AnnealingOptions;
use graspkit_planner::antipodal::AntipodalOptions;
use graspkit_planner::normal_constrained::NormalOptions;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};

/// A planning request. [`Default`] holds `graspkit plan`'s defaults (with no object and no
/// gripper yet).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlanRequest {
    pub object: ObjectSpec,
    pub gripper: GripperRef,
    pub planner: PlannerSpec,
    pub quality: QualitySpec,
    pub budget: BudgetSpec,
    pub relevance: RelevanceSpec,
    /// Lift-test the grasps and keep only those held (None: no lift test).
    pub validate: Option<ValidateOptions>,
    pub output: OutputSpec,
}

/// The object to plan for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObjectSpec {
    /// Mesh file (STL, OBJ, PLY), in metres after `scale`.
    pub mesh: PathBuf,
    /// Multiplies the mesh's coordinates (0.001 for a mesh in millimetres).
    pub scale: f64,
    /// kg, for the lift test (None: the mesh's volume at 1000 kg/m³).
    pub mass: Option<f64>,
}

impl Default for ObjectSpec {
    fn default() -> Self {
        ObjectSpec {
            mesh: PathBuf::new(),
            scale: 1.0,
            mass: None,
        }
    }
}

/// Which planner, with all its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlannerSpec {
    /// None: the gripper's default ([`PlannerName::default_for`]).
    pub name: Option<PlannerName>,
    /// Seeds every restart's random stream: the same seed, the same grasps.
    pub seed: u64,
    /// Virtual contact set of the energy (a set name or `mixed`; None: the first set).
    pub contacts: Option<String>,
    /// Simulated annealing's schedule and energy (used when `name` is `sa`).
    pub annealing: AnnealingOptions,
    /// The normal-constrained planner's bounds (used when `name` is `normal`).
    pub normal: NormalOptions,
    /// The antipodal sampler's settings (used when `name` is `antipodal`).
    pub antipodal: AntipodalOptions,
}

impl Default for PlannerSpec {
    fn default() -> Self {
        PlannerSpec {
            name: None,
            seed: 1,
            contacts: None,
            annealing: AnnealingOptions::default(),
            normal: NormalOptions::default(),
            antipodal: AntipodalOptions::default(),
        }
    }
}

/// The grasp quality model and the threshold of what is kept.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QualitySpec {
    /// Coulomb friction coefficient.
    pub mu: f64,
    /// Edges of each linearised friction cone.
    pub edges: usize,
    /// Multiplies torques in the wrench space, 1/m (None: 1/rho of the object).
    pub torque_scale: Option<f64>,
    /// Keep only force-closure grasps with Ferrari–Canny ε at least this.
    pub min_epsilon: f64,
    /// How grasps are ranked: `epsilon` (force-closure grasps, highest ε first) or
    /// `energy` (every closed grasp, lowest contact energy first: the Velvet paper's
    /// ranking, which distrusts wrench metrics on reconstructed models).
    pub rank: Rank,
}

impl Default for QualitySpec {
    fn default() -> Self {
        QualitySpec {
            mu: graspkit_quality::DEFAULT_MU,
            edges: graspkit_quality::DEFAULT_EDGES,
            torque_scale: None,
            min_epsilon: 0.0,
            rank: Rank::Epsilon,
        }
    }
}

/// When the run stops.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BudgetSpec {
    /// Distinct grasps wanted; planning stops once it has them.
    pub grasps: usize,
    /// Most restarts (None: the planner's cap, [`PlannerName::default_restarts`]).
    pub max_restarts: Option<u64>,
    /// Wall-time limit, seconds (makes the output machine-dependent).
    pub time_limit: Option<f64>,
    /// Also keep closed grasps without force closure (ranked after those with it).
    pub keep_all: bool,
}

impl Default for BudgetSpec {
    fn default() -> Self {
        BudgetSpec {
            grasps: 300,
            max_restarts: None,
            time_limit: None,
            keep_all: false,
        }
    }
}

/// The relevance filter (the pipeline paper §4.1): grasps whose frames are within
/// `distance` and whose corresponding axes are all within `angle_degrees` are one grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RelevanceSpec {
    /// Metres.
    pub distance: f64,
    /// Degrees.
    pub angle_degrees: f64,
    /// A grasp turned half a turn about its approach axis is the same grasp (None: yes for
    /// parallel jaws, whose two jaws are interchangeable).
    pub half_turn_symmetric: Option<bool>,
}

impl Default for RelevanceSpec {
    fn default() -> Self {
        RelevanceSpec {
            distance: 0.01,
            angle_degrees: 20.0,
            half_turn_symmetric: None,
        }
    }
}

/// The lift test `plan` runs on its grasps.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ValidateOptions {
    /// Squeeze per jaw of a parallel jaw, N.
    pub force: f64,
    /// Friction coefficient of the simulation.
    pub mu: f64,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            force: 40.0,
            mu: 0.8,
        }
    }
}

/// Where the grasps go (the front end writes them; None everywhere: standard output).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutputSpec {
    /// Grasp file to write.
    pub file: Option<PathBuf>,
    /// Its syntax (None: from the file's extension, else YAML).
    pub format: Option<Syntax>,
    /// Database to import the grasps into.
    pub db: Option<PathBuf>,
}

impl OutputSpec {
    /// The grasp file's syntax.
    pub fn syntax(&self) -> Syntax {
        self.format
            .or_else(|| self.file.as_deref().and_then(Syntax::from_path))
            .unwrap_or(Syntax::Yaml)
    }
}

impl PlanRequest {
    /// The request `graspkit plan --object OBJECT --gripper GRIPPER` makes.
    pub fn new(object: impl Into<PathBuf>, gripper: GripperRef) -> PlanRequest {
        let mut r = PlanRequest {
            gripper,
            ..PlanRequest::default()
        };
        r.object.mesh = object.into();
        r
    }

    /// Reads a launch file (YAML). Unknown keys are refused with their dotted path; relative
    /// paths in it are relative to the file's folder.
    pub fn load(path: &Path) -> Result<PlanRequest> {
        let text = read_text(path)?;
        let name = path.display();
        let raw: Value =
            serde_saphyr::from_str(&text).map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
        let mut req = match raw {
            Value::Null => PlanRequest::default(),
            Value::Object(_) => {
                if let Some(e) = unknown_key(&raw, &schema(), "") {
                    return Err(Error::bad_input(format!("{name}: {e}")));
                }
                let req: PlanRequest = serde_saphyr::from_str(&text)
                    .map_err(|e| Error::bad_input(format!("{name}: {e}")))?;
                req.check_values().map_err(|e| e.context(&name))?;
                req
            }
            _ => {
                return Err(Error::bad_input(format!(
                    "{name}: a plan configuration is a mapping of sections (object, gripper, planner, quality, budget, relevance, validate, output)"
                )));
            }
        };
        req.rebase(path.parent().unwrap_or(Path::new("")));
        Ok(req)
    }

    /// Sets the field at the dotted `key` (`planner.annealing.t0`) to `value`, a YAML value
    /// (`1e5`, `sa`, `{force: 30}`, `null`): what `plan --set KEY=VALUE` does.
    pub fn set(&mut self, key: &str, value: &str) -> Result<()> {
        let bad = |m: String| Error::bad_input(format!("--set {key}: {m}"));
        let value: Value = serde_saphyr::from_str(value).map_err(|e| bad(e.to_string()))?;
        let mut doc = serde_json::to_value(&*self).map_err(|e| bad(e.to_string()))?;
        let schema = schema();
        let (mut node, mut shape) = (&mut doc, &schema);
        let parts: Vec<&str> = key.split('.').collect();
        for (i, part) in parts.iter().enumerate() {
            let here = parts[..i].join(".");
            let Some(sub) = shape.get(part) else {
                return Err(bad(unknown_key_message(
                    &parts[..=i].join("."),
                    &here,
                    shape,
                )));
            };
            if node.is_null() {
                // An absent optional section (validate: null) starts from its defaults.
                *node = shape.clone();
            }
            let Some(map) = node.as_object_mut() else {
                return Err(bad(format!("{here} is not a section")));
            };
            let slot = map.entry(part.to_string()).or_insert(Value::Null);
            if i + 1 == parts.len() {
                *slot = value.clone();
            }
            (node, shape) = (slot, sub);
        }
        let changed: PlanRequest = serde_json::from_value(doc).map_err(|e| bad(e.to_string()))?;
        changed
            .check_values()
            .map_err(|e| e.context(format!("--set {key}")))?;
        *self = changed;
        Ok(())
    }

    /// The request with every default the run would choose made explicit (the planner the
    /// gripper gets, its restart cap, the filter's symmetry), checked; `plan` runs this.
    pub fn effective(&self) -> Result<(PlanRequest, Gripper)> {
        if self.object.mesh.as_os_str().is_empty() {
            return Err(Error::bad_input(
                "no object: give --object MESH or object.mesh in the configuration",
            ));
        }
        if self.gripper.name.is_empty() {
            return Err(Error::bad_input(
                "no gripper: give --gripper NAME or gripper.name in the configuration",
            ));
        }
        let g = resolve_gripper(&self.gripper)?;
        let mut r = self.clone();
        let kind = match r.planner.name {
            Some(p) => p,
            None => PlannerName::default_for(&g)?,
        };
        r.planner.name = Some(kind);
        r.budget.max_restarts = Some(r.budget.max_restarts.unwrap_or(kind.default_restarts()));
        let jaw = g.max_jaw_opening().is_some();
        r.relevance.half_turn_symmetric = Some(r.relevance.half_turn_symmetric.unwrap_or(jaw));
        r.check_values()?;
        if r.quality.rank == Rank::Energy && !kind.uses_energy() {
            return Err(Error::bad_input(format!(
                "rank energy needs a planner with an energy (sa or normal); {} has none",
                kind.as_str()
            )));
        }
        if kind.needs_jaw() && !jaw {
            return Err(Error::bad_input(format!(
                "--planner antipodal needs a parallel jaw; {} is not one (use sa or normal)",
                g.name()
            )));
        }
        Ok((r, g))
    }

    /// Checks every number of the request against its range (all three planners'
    /// sections, whichever runs); the error names the field.
    pub fn check_values(&self) -> Result<()> {
        let req = self;
        let o = &req.object;
        if !(o.scale.is_finite() && o.scale > 0.0) {
            return Err(Error::bad_input("object.scale must be a positive number"));
        }
        if o.mass.is_some_and(|m| !(m.is_finite() && m > 0.0)) {
            return Err(Error::bad_input(
                "object.mass must be a positive number of kg",
            ));
        }
        let q = &req.quality;
        check_friction(q.mu, q.edges)?;
        let torque_ok = |t: f64| t.is_finite() && t > 0.0 && t <= MAX_TORQUE_SCALE;
        if q.torque_scale.is_some_and(|t| !torque_ok(t)) {
            return Err(Error::bad_input(format!(
                "quality.torque_scale must be > 0 and at most {MAX_TORQUE_SCALE:e} 1/m"
            )));
        }
        if !(q.min_epsilon.is_finite() && (0.0..=1.0).contains(&q.min_epsilon)) {
            return Err(Error::bad_input(
                "quality.min_epsilon must be between 0 and 1",
            ));
        }
        if q.rank == Rank::Energy && q.min_epsilon > 0.0 {
            return Err(Error::bad_input(
                "quality.min_epsilon needs rank epsilon: ranking by energy keeps grasps without force closure",
            ));
        }
        let b = &req.budget;
        if b.grasps == 0 || b.max_restarts == Some(0) {
            return Err(Error::bad_input(
                "budget.grasps and budget.max_restarts must be at least 1",
            ));
        }
        if b.time_limit.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
            return Err(Error::bad_input(
                "budget.time_limit must be a positive number of seconds",
            ));
        }
        let r = &req.relevance;
        let merge_ok =
            r.distance.is_finite() && r.distance >= 0.0 && (0.0..=180.0).contains(&r.angle_degrees);
        if !merge_ok {
            return Err(Error::bad_input(
                "relevance.distance must be >= 0 metres and relevance.angle_degrees between 0 and 180",
            ));
        }
        if let Some(v) = &req.validate {
            let ok = v.force.is_finite() && v.force > 0.0 && v.mu.is_finite() && v.mu >= 0.0;
            if !ok {
                return Err(Error::bad_input(
                    "validate.force must be > 0 N and validate.mu >= 0",
                ));
            }
        }
        for kind in PlannerName::ALL {
            kind.check_options(&req.planner)?;
        }
        Ok(())
    }

    /// The request as a launch file (`plan --print-config`): YAML that [`PlanRequest::load`]
    /// reads back to the same request.
    pub fn to_yaml(&self) -> String {
        let body = serde_saphyr::to_string(self).expect("a plan request serialises");
        format!(
            "# graspkit plan configuration (graspkit {}); schema: docs/plan-config.md\n{body}",
            env!("CARGO_PKG_VERSION")
        )
    }

    /// Makes the relative paths of a file read from `dir` relative to the working folder.
    fn rebase(&mut self, dir: &Path) {
        let join = |p: &mut PathBuf| {
            if p.is_relative() && !p.as_os_str().is_empty() {
                *p = dir.join(&*p);
            }
        };
        join(&mut self.object.mesh);
        if let Some(p) = self.gripper.sidecar.as_mut() {
            join(p);
        }
        for p in [&mut self.output.file, &mut self.output.db]
            .into_iter()
            .flatten()
        {
            join(p);
        }
        // A URDF's path follows the file; a built-in name (or a misspelt one) stays a name.
        let urdf = Path::new(&self.gripper.name)
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("urdf"));
        if urdf && crate::gripper::builtin_gripper(&self.gripper.name).is_none() {
            let mut p = PathBuf::from(&self.gripper.name);
            join(&mut p);
            self.gripper.name = p.display().to_string();
        }
    }
}

/// Every key a launch file may hold, with the defaults as values (optional sections and
/// fields filled in so that their keys are known).
fn schema() -> Value {
    let full = PlanRequest {
        validate: Some(ValidateOptions::default()),
        gripper: GripperRef {
            name: String::new(),
            sidecar: Some(PathBuf::new()),
        },
        ..PlanRequest::default()
    };
    serde_json::to_value(&full).expect("a plan request serialises")
}

/// The first key of `value` that `shape` does not have, as a message with its path.
fn unknown_key(value: &Value, shape: &Value, path: &str) -> Option<String> {
    let (Value::Object(v), Value::Object(s)) = (value, shape) else {
        return None;
    };
    v.iter().find_map(|(k, sub)| {
        let here = if path.is_empty() {
            k.clone()
        } else {
            format!("{path}.{k}")
        };
        match s.get(k) {
            None => Some(unknown_key_message(&here, path, shape)),
            Some(shape) => unknown_key(sub, shape, &here),
        }
    })
}

fn unknown_key_message(key: &str, parent: &str, shape: &Value) -> String {
    let known: Vec<&str> = shape
        .as_object()
        .map(Map::keys)
        .into_iter()
        .flatten()
        .map(String::as_str)
        .collect();
    let parent = if parent.is_empty() {
        "the top level"
    } else {
        parent
    };
    if known.is_empty() {
        format!("unknown key `{key}`: {parent} has no keys")
    } else {
        format!(
            "unknown key `{key}` (keys of {parent}: {})",
            known.join(", ")
        )
    }
}
