# A grasp synthesis launch file (the pipeline paper's §4.1): every setting of
# `graspkit plan`, here at the values of its Table 1 runs on the L-bracket.
#   graspkit plan --config examples/plan.yaml -o bracket_grasps.yaml
# Flags override the file (--grasps 50), --set overrides one key
# (--set planner.annealing.t0=1e5), --print-config shows what a run will use.
# Schema and units: docs/plan-config.md. Relative paths are relative to this file.
object:
  mesh: parts/l-bracket.stl  # STL, OBJ or PLY
  scale: 1.0                 # multiplies the mesh's coordinates (0.001 for mm)
  mass: null                 # kg, for the lift test; null: volume at 1000 kg/m³
gripper:
  name: robotiq-2f85         # a built-in name, or a .urdf file
  sidecar: null              # the URDF's grasp sidecar; null: beside the URDF
planner:
  name: sa                   # sa, normal or antipodal; null: the gripper's default
  seed: 1
  contacts: null             # virtual contact set of the energy; null: the first
  annealing:                 # simulated annealing (Ingber's schedule, GraspIt!'s values)
    steps: 4000              # steps per restart (GraspIt!: 70000)
    schedule_span: 70000     # schedule steps a restart cools over
    t0: 1000000.0            # starting temperature T0
    k0: 30000                # starting step K0
    neighbour_c: 7.0         # schedule constant c, neighbour generation
    neighbour_dims: 8.0      # schedule dimension D, neighbour generation
    error_c: 7.0             # c for the acceptance test
    error_dims: 8.0          # D for the acceptance test
    neighbour_adjust: 1.0    # multiplies every variable's largest jump
    error_adjust: 1.0e-6     # energy scaling before the Metropolis test
    best_list: 20            # lowest-energy states kept and closed per restart
    distance_scale: 0.02     # the contact energy's distance scale, m
    duplicate_distance: 0.01 # best-list states this close (m) ...
    duplicate_angle: 0.3490658503988659  # ... and this close (rad) are one
  normal:                    # the normal-constrained planner (Velvet, Algorithm 1)
    rolls: 4                 # initial rolls per vertex
    delta_roll: 0.3141592653589793   # roll range about its start, rad
    delta_pitch: 0.3141592653589793  # pitch range, rad
    delta_offset: 0.4        # approach offset range, m (clamped to the object's diameter)
    max_energy: 20.0         # largest energy kept
    optimizer: annealing     # or nelder_mead
    evaluations: 120         # energy evaluations per search
    schedule:                # the annealing schedule (GraspIt!'s)
      schedule_span: 70000
      t0: 1000000.0
      k0: 30000
      neighbour_c: 7.0
      neighbour_dims: 8.0
      error_c: 7.0
      error_dims: 8.0
      neighbour_adjust: 1.0
      error_adjust: 0.000001
    distance_scale: 0.02     # m
  antipodal:                 # the antipodal sampler (parallel jaws)
    samples_per_restart: 32
    depth: null              # largest shift along the approach, m; null: from the pads
    clearance: 0.002         # free width each side when fitting the open jaws, m
quality:
  mu: 0.5                    # Coulomb friction coefficient
  edges: 8                   # friction cone edges
  torque_scale: null         # 1/m; null: 1/rho of the object
  min_epsilon: 0.0           # keep force-closure grasps with epsilon at least this
  rank: epsilon              # or energy: every closed grasp, lowest energy first
budget:
  grasps: 300                # distinct grasps wanted
  max_restarts: 30           # the paper's 30 iterations; null: the planner's cap
  time_limit: null           # seconds; machine-dependent output when it stops a run
  keep_all: false            # also keep closed grasps without force closure
relevance:                   # grasps this close are one (the paper: 1 cm, 20°)
  distance: 0.01             # m
  angle_degrees: 20.0
  half_turn_symmetric: null  # null: yes for parallel jaws
validate: null               # or {force: 40.0, mu: 0.8}: keep only lift-tested grasps
output:
  file: null                 # grasp file; null: standard output (or -o FILE)
  format: null               # yaml or json; null: from the file's extension
  db: null                   # also import the grasps into this SQLite database
