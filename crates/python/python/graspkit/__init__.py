"""graspkit: robot grasp analysis, synthesis, selection and physics validation.

The functions call the same Rust use cases as the ``graspkit`` command line and HTTP
service, so the same seed gives the same grasps. Units are SI (metres, radians, newtons,
kilograms); poses are ``X_AB`` (frame B in frame A) as 4x4 homogeneous matrices or
``(position, quaternion_xyzw)`` pairs; ``X_OG`` is the grasp frame G in the object frame O.
Long calls release the GIL and take ``threads``.
"""

from ._graspkit import (
    CorruptDataError,
    GraspDb,
    GraspFile,
    GraspkitError,
    GraspkitIOError,
    Gripper,
    InputError,
    InternalError,
    Mesh,
    NotFoundError,
    PlanResult,
    QualityBatch,
    Report,
    Selector,
    Trajectory,
    __version__,
    design,
    evaluate,
    inhand_capability,
    inhand_plan,
    inhand_primitive,
    plan,
    quality,
    quality_batch,
    simulate_lift,
    simulate_pull_in,
)

__all__ = [
    "CorruptDataError",
    "GraspDb",
    "GraspFile",
    "GraspkitError",
    "GraspkitIOError",
    "Gripper",
    "InputError",
    "InternalError",
    "Mesh",
    "NotFoundError",
    "PlanResult",
    "QualityBatch",
    "Report",
    "Selector",
    "Trajectory",
    "__version__",
    "design",
    "evaluate",
    "inhand_capability",
    "inhand_plan",
    "inhand_primitive",
    "plan",
    "quality",
    "quality_batch",
    "simulate_lift",
    "simulate_pull_in",
]
