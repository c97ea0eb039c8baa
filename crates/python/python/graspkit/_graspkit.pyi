"""Type stubs of the extension module. Units are SI: metres, radians, newtons, kilograms.

Poses (``PoseLike``) are ``X_AB``, frame B in frame A: a 4x4 homogeneous matrix
``[[R, p], [0, 0, 0, 1]]`` (numpy array or nested lists) or a pair
``(position [x, y, z], quaternion [x, y, z, w])``. They are checked as poses read from
files are: finite, within 1 km of the origin, R a rotation to 1e-6.
"""

from os import PathLike
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathArg = Union[str, "PathLike[str]"]
ArrayLike = npt.ArrayLike
PoseLike = Union[npt.ArrayLike, Tuple[Sequence[float], Sequence[float]]]
GripperLike = Union["Gripper", str]

class GraspkitError(Exception):
    """Any graspkit failure; the message names the file, the place and the problem."""

class InputError(GraspkitError):
    """An argument or a file the caller named is wrong (the CLI's exit code 2)."""

class NotFoundError(GraspkitError):
    """Something named does not exist: a gripper, an object in the database."""

class CorruptDataError(GraspkitError):
    """A file or database is damaged."""

class GraspkitIOError(GraspkitError):
    """Reading or writing failed for a reason outside the input."""

class InternalError(GraspkitError):
    """A failure inside graspkit: a bug to report."""

class Report:
    """A library report: fields as attributes, ``to_dict()`` the JSON the CLI prints."""

    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]:
        """A deep copy of the report as a dict."""
    def keys(self) -> list[str]: ...

class Mesh:
    """A validated, welded triangle mesh in its object frame O, metres."""

    @staticmethod
    def load(path: PathArg, scale: float = 1.0) -> "Mesh":
        """Reads STL, OBJ or PLY (metres) or a built-in object by name (``ketchup``...)."""
    @staticmethod
    def from_arrays(vertices: ArrayLike, faces: ArrayLike, name: str = "mesh") -> "Mesh":
        """``vertices`` (N, 3) metres in O; ``faces`` (M, 3) indices, counter-clockwise."""
    @staticmethod
    def make(shape: str, name: Optional[str] = None, **params: Any) -> "Mesh":
        """A parametric object as ``graspkit mesh make`` builds it: ``make("sphere",
        radius=0.03, segments=32, rings=16)``, ``make("box", size=[0.05, 0.06, 0.1])``."""
    @staticmethod
    def from_trimesh(mesh: Any, name: Optional[str] = None) -> "Mesh":
        """From a ``trimesh.Trimesh`` (or anything with ``vertices`` and ``faces``)."""
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """(N, 3) vertex positions p_OV, metres."""
    @property
    def faces(self) -> npt.NDArray[np.uint32]:
        """(M, 3) triangles as vertex indices."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> Optional[str]:
        """The file it was read from, or None."""
    @property
    def scale(self) -> float: ...
    def info(self, density: float = 1000.0) -> Report:
        """Validation and mass properties at ``density`` kg/m^3 (``mesh info --json``)."""
    def __len__(self) -> int: ...

class Gripper:
    """A hand: links, joints (radians or metres), grasp frame G, eigengrasps, contacts."""

    @staticmethod
    def builtin(name: str) -> "Gripper": ...
    @staticmethod
    def from_urdf(path: PathArg, sidecar: Optional[PathArg] = None) -> "Gripper":
        """A URDF with its grasp-metadata sidecar (default: the URDF path with .yaml)."""
    @staticmethod
    def load(name: str) -> "Gripper":
        """A built-in name or a .urdf path, as the CLI's --gripper."""
    @staticmethod
    def builtin_names() -> list[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def link_names(self) -> list[str]: ...
    @property
    def open_joints(self) -> npt.NDArray[np.float64]:
        """Joint values of the open posture."""
    @property
    def max_opening(self) -> Optional[float]:
        """Parallel jaws: the widest opening, metres."""
    def describe(self) -> Report: ...
    def export(self, folder: PathArg) -> str:
        """Writes URDF + sidecar + meshes into ``folder``; returns the URDF's path."""

class GraspFile:
    """Planned grasps (graspkit.grasps/1): object, gripper, quality model, grasps."""

    @staticmethod
    def read(path: PathArg) -> "GraspFile": ...
    @staticmethod
    def parse(text: str, name: str = "grasps") -> "GraspFile": ...
    def to_text(self, syntax: str = "yaml") -> str:
        """``yaml`` or ``json``, byte-identical to the CLI's file."""
    def write(self, path: PathArg) -> None:
        """Atomic write; ``.json`` writes JSON, anything else YAML."""
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Report: ...
    @property
    def object_name(self) -> str: ...
    @property
    def gripper_name(self) -> str: ...
    @property
    def ids(self) -> npt.NDArray[np.uint64]: ...
    @property
    def poses(self) -> npt.NDArray[np.float64]:
        """(N, 4, 4) X_OG: the grasp frame G in the object frame O."""
    @property
    def epsilon(self) -> npt.NDArray[np.float64]:
        """(N,) Ferrari-Canny L1 epsilon."""
    @property
    def volume(self) -> npt.NDArray[np.float64]:
        """(N,) grasp wrench space volume."""
    @property
    def force_closure(self) -> npt.NDArray[np.bool_]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joints(self) -> npt.NDArray[np.float64]:
        """(N, J) joint values in ``joint_names`` order (NaN where not given)."""
    def to_dict(self) -> dict[str, Any]: ...

class PlanResult:
    @property
    def grasps(self) -> GraspFile:
        """The grasps, best first."""
    @property
    def summary(self) -> Report:
        """Planner, restarts, stop reason, counts, best epsilon, seconds."""
    @property
    def validation(self) -> Optional[Report]:
        """Lift-test summary when planned with ``validate=True``."""
    @property
    def warnings(self) -> list[str]: ...
    @property
    def no_grasp(self) -> Optional[str]:
        """Why nothing was found, when nothing was."""
    def __len__(self) -> int: ...

class QualityBatch:
    @property
    def epsilon(self) -> npt.NDArray[np.float64]: ...
    @property
    def volume(self) -> npt.NDArray[np.float64]: ...
    @property
    def force_closure(self) -> npt.NDArray[np.bool_]: ...
    def __len__(self) -> int: ...

class GraspDb:
    """A SQLite grasp database (created on first import)."""

    def __init__(self, path: PathArg) -> None: ...
    @property
    def path(self) -> str: ...
    def import_grasps(
        self,
        grasps: Union[GraspFile, PathArg],
        *,
        object: Optional[Mesh] = None,
        replace: bool = False,
        source: str = "python",
    ) -> Report: ...
    def export(self, object: str, gripper: Optional[str] = None) -> GraspFile: ...
    def objects(self) -> list[Report]: ...
    def review(self, ids: Sequence[int], verdict: str, reason: Optional[str] = None) -> int:
        """``verdict``: accepted, rejected or pending; returns how many changed."""
    def check(self) -> Report: ...
    def selector(self, config: PathArg) -> "Selector":
        """Selection with the configuration select.yaml (robot, tool, heuristics)."""

class Trajectory:
    """A recorded run read back (``record="run.json"`` of ``inhand_primitive``,
    ``simulate_pull_in``; ``graspkit simulate lift --record``): poses in the world
    frame W over time."""

    @staticmethod
    def load(path: PathArg) -> "Trajectory":
        """Reads a ``graspkit.trajectory/1`` JSON file; errors name the file and field."""
    @property
    def object(self) -> str: ...
    @property
    def gripper(self) -> str: ...
    @property
    def grasp_id(self) -> Optional[int]:
        """A lift test's grasp id, else None."""
    @property
    def verdict(self) -> Optional[str]:
        """A lift test's verdict (``held`` or the failure), else None."""
    @property
    def links(self) -> list[str]:
        """Link names, in the order of ``X_WL``'s second axis."""
    @property
    def t(self) -> npt.NDArray[np.float64]:
        """Seconds since the start, (T,)."""
    @property
    def X_WO(self) -> npt.NDArray[np.float64]:
        """The object's pose per frame, (T, 4, 4)."""
    @property
    def X_WL(self) -> npt.NDArray[np.float64]:
        """Every link's pose per frame, (T, L, 4, 4)."""
    def __len__(self) -> int: ...

class Selector:
    def select(
        self,
        object: str,
        object_pose: PoseLike,
        *,
        scene: Optional[PathArg] = None,
        reference_pose: Optional[PoseLike] = None,
        gripper: Optional[str] = None,
        top: int = 5,
        target: Optional[str] = None,
    ) -> Report:
        """Ranks stored grasps for ``object`` seen at ``X_BO`` (object in base frame B);
        ``target`` names the scene object that is the object itself."""

def quality(
    points: ArrayLike,
    normals: ArrayLike,
    *,
    torque_scale: float,
    mu: float = 0.5,
    edges: int = 8,
    center_of_mass: Optional[ArrayLike] = None,
) -> Report:
    """Epsilon, volume, force closure of contacts (N, 3) in O, normals into the object;
    torques about ``center_of_mass`` times ``torque_scale`` (1/rho, 1/m)."""

def quality_batch(
    points: npt.NDArray[np.float64],
    normals: npt.NDArray[np.float64],
    *,
    torque_scale: Union[float, npt.NDArray[np.float64]],
    mu: float = 0.5,
    edges: int = 8,
    center_of_mass: Optional[ArrayLike] = None,
    threads: Optional[int] = None,
) -> QualityBatch:
    """``quality`` of B grasps of K contacts: (B, K, 3) float64 arrays, in parallel."""

def evaluate(
    object: Mesh,
    gripper: GripperLike,
    pose: PoseLike,
    *,
    joints: Union[None, Mapping[str, float], ArrayLike] = None,
    close: bool = True,
    mu: float = 0.5,
    edges: int = 8,
) -> Report:
    """The hand at X_OG (closed onto the object when ``close``): contacts (link, point
    ``p_OC`` m, normal into the object, in O), quality (epsilon, volume, force_closure),
    joints by name, collisions, as ``graspkit grasp eval --json``. Also as float64
    arrays: ``contact_points`` and ``contact_normals`` (K, 3) in O, ``joint_values`` (J,)
    in ``gripper.joint_names`` order (radians or metres)."""

def plan(
    object: Mesh,
    gripper: GripperLike,
    *,
    planner: Optional[str] = None,
    grasps: Optional[int] = None,
    seed: Optional[int] = None,
    max_restarts: Optional[int] = None,
    time_limit: Optional[float] = None,
    mu: Optional[float] = None,
    edges: Optional[int] = None,
    min_epsilon: Optional[float] = None,
    rank: Optional[str] = None,
    contacts: Optional[str] = None,
    keep_all: bool = False,
    validate: bool = False,
    config: Optional[PathArg] = None,
    settings: Optional[Mapping[str, Any]] = None,
    threads: Optional[int] = None,
    progress: Optional[Callable[[dict[str, Any]], None]] = None,
) -> PlanResult:
    """Plans grasps (defaults: 300 grasps, seed 1, the gripper's default planner);
    ``rank`` "epsilon" (force-closure grasps by ε) or "energy" (every closed grasp by
    energy); ``contacts`` a contact set or "mixed" (an equal union of per-set plans);
    ``config`` a launch file, ``settings`` its dotted keys; same seed, same grasps as
    ``graspkit plan``."""

def simulate_lift(
    object: Mesh,
    gripper: GripperLike,
    grasps: Union[GraspFile, PathArg],
    *,
    force: float = 40.0,
    mu: float = 0.8,
    mass: Optional[float] = None,
    density: float = 1000.0,
    collision: str = "auto",
    record: Optional[PathArg] = None,
    record_id: int = 0,
    closing_mode: Optional[str] = None,
    threads: Optional[int] = None,
) -> Report:
    """Close, lift 10 cm, shake, hold (rapier3d); verdicts per grasp. ``record`` (.json
    or .glb) writes the run of grasp ``record_id`` (``Trajectory.load`` reads it).
    ``closing_mode`` "free" (the object floats while the hand closes) or "on_support"
    (it stands on a table under gravity); None: the gripper's own."""

def design(
    objects: Sequence[Union[Mesh, PathArg]],
    *,
    threads: Optional[int] = None,
    progress: Optional[Callable[[dict[str, Any]], None]] = None,
    **options: Any,
) -> Report:
    """Grows a modular gripper until a grasp of every object reaches ``q_desired``
    (``graspkit design``); ``options`` are the request's fields (q_desired, poses,
    max_modules_per_finger, planner, bases, twists, mu, seed, module, scale, out).
    Meshes come at their own scale (the request takes it); paths and built-in names are
    loaded at ``scale``. ``progress`` sees {modules, evaluated, best} per configuration;
    an exception in it or Ctrl-C stops the search after the batch under way and is
    raised."""

def inhand_primitive(
    object: Union[Mesh, PathArg],
    primitive: str,
    amount: float,
    *,
    pose: Optional[Union[PoseLike, PathArg]] = None,
    threads: Optional[int] = None,
    **options: Any,
) -> Report:
    """A belt primitive on a held object in physics (``graspkit inhand primitive``):
    ``translate`` along z of G (``amount`` metres), ``pitch`` about x or ``roll`` about y
    (radians), the hand at ``pose`` (``X_OG``, or a grasp pose file; None: G at the mesh
    frame). ``options`` are the request's fields (gripper, closed_loop, grasp_force N,
    trials, seed, perturb_position m, perturb_angle rad, gravity, record,
    target={mu, mass, density, collision})."""

def inhand_capability(
    object: Union[Mesh, PathArg],
    *,
    pose: Optional[Union[PoseLike, PathArg]] = None,
    **options: Any,
) -> Report:
    """Which primitives can move the object at the grasp ``pose`` (``X_OG``)
    (``graspkit inhand capability``): force along z (N) and torques about x and y (N m)
    the sliding belts deliver against the object's weight; ``grasp_force`` 40 N."""

def inhand_plan(
    object: Union[Mesh, PathArg],
    start: Union[PoseLike, PathArg],
    goal: Union[PoseLike, PathArg],
    *,
    execute: Optional[Union[bool, Mapping[str, Any]]] = None,
    **options: Any,
) -> Report:
    """A grasp-to-grasp plan of belt primitives (``graspkit inhand plan``, RRT-Connect
    over a quasi-static model) from ``start`` to ``goal`` (``X_OG`` each, or grasp pose
    files). ``options``: gripper ({"name": "bop"}), seed (0), time_limit (5 s), out (the
    report as .json or .yaml), record (the physics run, .json or .glb; needs execute).
    ``execute`` True or {mass kg, mu 0.5, grasp_force 20 N} also runs the plan in
    physics. The report's poses (``plan.start``, ``plan.goal``, each step's ``X_GO``) are
    ``X_GO``, the object in the hand frame G."""

def inhand_modes(object: Union[Mesh, PathArg], **options: Any) -> Report:
    """An object's grasp modes for belt fingers (``graspkit inhand modes``): sampled
    grasps grouped by the smooth hull surface under each finger (``label`` ``{low,
    high}``), between which no primitive sequence leads. ``options``: gripper ({"name":
    "bop"}), grasps (200), connect (3 plans per mode), plan_time (2 s), seed (0)."""

def simulate_pull_in(
    object: Union[Mesh, PathArg],
    gripper: GripperLike,
    pose: Union[PoseLike, PathArg],
    *,
    joints: Optional[Mapping[str, float]] = None,
    **options: Any,
) -> Report:
    """Belts pull a fingertip grasp into the hand (``graspkit simulate pull-in``, gravity
    off): ``pose`` is ``X_OG`` (or a grasp pose file) with ``joints`` by name.
    ``options``: belt_speed (0.05 m/s), duration (2 s), record (.json or .glb path),
    target={mu 0.8, mass kg, density kg/m^3, collision}. Reports contacts_before/after
    (links), travel toward the palm (m), pull_out_before/after (N)."""

def frog_calibrate(
    *,
    trials: int = 10,
    seed: int = 1,
    output: Optional[PathArg] = None,
) -> Report:
    """f_nc(p), the cable tension that keeps FROG closing with nothing in it, from
    ``trials`` contact-free closes in simulation (``graspkit frog calibrate``): position
    (m) and tension (N) arrays, spread, by_orientation; written to ``output`` (JSON)
    when given."""

def frog_grasp(
    object: PathArg,
    *,
    mode: str = "hard",
    epsilon: float = 0.1,
    depth: Optional[float] = None,
    calibration: Optional[PathArg] = None,
    flexure_model: Optional[PathArg] = None,
    hold: float = 0.0,
) -> Report:
    """Closes FROG's cable on the mesh ``object`` in simulation (``graspkit frog
    grasp``): ``mode`` "hard" (10 N) or "soft" (f_nc(p) + 0.3 N + ``epsilon``); the palm
    ``depth`` m above the object's centre; ``flexure_model`` a model file or "reference"
    for viscoelastic flexures, held ``hold`` s. Report: grasp_type, fingers, contacts,
    tension, max_stiffness (N/m), closed_force and total_force (N), trace."""

def frog_pull(
    object: PathArg,
    *,
    modes: Sequence[str] = ("hard", "soft"),
    speed: float = 1.0e-3,
    max_force: float = 250.0,
    mu: float = 0.8,
    gap: float = 0.005,
    epsilon: float = 0.1,
    calibration: Optional[PathArg] = None,
) -> Report:
    """Grasps the mesh ``object`` with FROG in each of ``modes`` and pulls it out at
    ``speed`` m/s until it leaves or ``max_force`` N (``graspkit frog pull``). Report:
    pulls (mode, grasp_type, grip_force, peak N, peak_at m, end, samples)."""

def frog_flexure_data(
    *,
    noise: float = 3.5e-3,
    seed: int = 1,
    duration: float = 3600.0,
    dt: float = 0.05,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The FROG thesis's chirp torsion test on graspkit's reference flexure
    (``graspkit frog flexure-data``): ``(t, angle, torque)`` in s, rad and N m, sampled
    every ``dt`` s, with seeded Gaussian torque noise of ``noise`` N m."""

def frog_flexure_fit(
    angle: npt.ArrayLike,
    torque: npt.ArrayLike,
    dt: float,
    *,
    order: int = 5,
    compare_reference: bool = False,
    epsilon: float = 0.1,
) -> Report:
    """Fits a Generalized Maxwell flexure model of ``order`` branches to 1-D ``angle``
    (rad) and ``torque`` (N m) arrays sampled every ``dt`` s (``graspkit frog
    flexure-fit``): model (k_inf, branches of stiffness and time_constant), poles, zeros,
    mse, relaxation after a ramp to 40 degrees, relaxation_curve, soft_force_increase at
    tension margin ``epsilon`` N, and with ``compare_reference`` the errors against the
    flexure ``frog_flexure_data`` simulates."""
