# Type stubs of varm's compiled module (python/src). Everything here is also
# importable from `varm` itself. Arrays are numpy float64; "view" means the
# array shares the C++ object's memory (read-only, valid while the object
# lives); every other returned array is a copy.
from enum import Enum
from os import PathLike
from typing import Any, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Vector = npt.NDArray[np.float64]
Matrix = npt.NDArray[np.float64]

__version__: str

class InputError(ValueError):
    """Bad user input, with the command line's message: "<field>: expected ..., found ..."."""
    field: str  # the field the message names ("" when the message is a syntax error etc.)

# --- model (arm, points, task) -------------------------------------------------

class JointType(Enum):
    Revolute = ...
    Prismatic = ...

class LinkSpec:
    """One link of a chain with the joint at its start (SI units)."""
    joint: JointType
    axis: Vector            # 3, in the link's frame F_k
    origin: Matrix          # 4 x 4 rigid transform: joint k's placement in E_{k-1}
    length: float
    mass: float
    com: Vector             # 3
    inertia: Matrix         # 3 x 3 about the com
    limits: Optional[tuple[float, float]]
    def __init__(self, joint: JointType = ..., axis: ArrayLike = ..., origin: ArrayLike = ...,
                 length: float = 1.0, mass: float = 0.0, com: ArrayLike = ..., inertia: ArrayLike = ...,
                 limits: Optional[tuple[float, float]] = None) -> None: ...

class Chain:
    """Immutable, validated serial chain. Raises InputError naming links[k] on bad data."""
    def __init__(self, links: Sequence[LinkSpec], base: ArrayLike = ..., tip: ArrayLike = ...) -> None: ...
    @staticmethod
    def planar(lengths: ArrayLike, masses: Optional[ArrayLike] = None, coms: Optional[ArrayLike] = None,
               inertias: Optional[ArrayLike] = None, base: ArrayLike = (0.0, 0.0),
               limits: Optional[Sequence[tuple[float, float]]] = None) -> "Chain":
        """The paper's planar arm: links along x, revolute joints about z, relative angles.
        coms: distance of each centre of mass from its joint (default: none, as massless links)."""
    @staticmethod
    def from_urdf(path: Union[str, PathLike], base_link: str = "", tip_link: str = "") -> "Chain":
        """The moving joints of a URDF file between base_link (default: the root) and tip_link
        (default: the one leaf), fixed joints folded in. InputError naming urdf, base_link or tip_link."""
    @property
    def dof(self) -> int: ...
    @property
    def is_planar(self) -> bool: ...
    @property
    def links(self) -> list[LinkSpec]: ...
    @property
    def base(self) -> Matrix: ...  # 4 x 4
    @property
    def tip(self) -> Matrix: ...   # 4 x 4

class PointSpec:
    """Where a virtual end-point sits (paper numbering: links and joints from 1)."""
    class Kind(Enum):
        Joint = ...
        LinkFraction = ...
        LinkOffset = ...
    kind: Kind
    index: int
    at: float
    offset: Vector
    @staticmethod
    def on_joint(k: int) -> "PointSpec": ...
    @staticmethod
    def on_link(k: int, at: float) -> "PointSpec": ...
    @staticmethod
    def at_offset(k: int, offset: ArrayLike) -> "PointSpec": ...

class TaskAxis(Enum):
    X = ...
    Y = ...
    Z = ...
    RX = ...
    RY = ...
    RZ = ...

class Task:
    """Task coordinates of every point: axes, or the scenario file's names ("x", "y", "z", "phi")."""
    def __init__(self, axes: Sequence[Union[TaskAxis, str]]) -> None: ...
    @staticmethod
    def planar_xy() -> "Task": ...
    @staticmethod
    def spatial_xyz() -> "Task": ...
    @property
    def axes(self) -> list[TaskAxis]: ...
    def __len__(self) -> int: ...

class VirtualArms:
    """Immutable description: the chain, its virtual points (the actual end-point is added last) and the task."""
    def __init__(self, chain: Chain, points: Sequence[PointSpec], task: Task = ...) -> None: ...
    @property
    def chain(self) -> Chain: ...
    @property
    def task(self) -> Task: ...
    @property
    def dof(self) -> int: ...         # m
    @property
    def num_points(self) -> int: ...  # n, the end-point included
    @property
    def task_dim(self) -> int: ...    # l
    @property
    def rows(self) -> int: ...        # l n
    def arc_length(self, i: int) -> float: ...

# --- kinematics (eq. 1-4) and the solver (eq. 5-16) ------------------------------

class Kinematics:
    """Workspace of the kinematics of one VirtualArms: compute() fills the views below in place."""
    def __init__(self, arms: VirtualArms) -> None: ...
    def compute(self, q: ArrayLike) -> None:
        """All points and the concatenated Jacobian J (eq. 1-3) in one pass."""
    def compute_positions(self, q: ArrayLike) -> None:
        """Points, joints and frames only (no J)."""
    @property
    def points(self) -> Matrix: ...           # view, 3 x n (planar: z = 0)
    @property
    def jacobian(self) -> Matrix: ...         # view, (l n) x m, Fortran order (no copy into Solver.solve)
    @property
    def joint_positions(self) -> Matrix: ...  # view, 3 x (m + 1)
    def joint_forces(self, forces: ArrayLike) -> Vector:
        """Eq. (4): tau = J^T F for the l n point forces F, at the last compute()."""

def kinematics(arms: VirtualArms, q: ArrayLike) -> tuple[Matrix, Matrix]:
    """(points 3 x n, J (l n) x m) at q, as copies."""

class IkCase(Enum):
    Redundant = ...        # Fig. 3a, eq. (15)
    OverConstrained = ...  # Fig. 3b, eq. (16)
    Exact = ...
    Singular = ...         # Fig. 3c

class RankDecomposition(Enum):
    ColumnPivotingQR = ...
    FullPivotingLU = ...
    Svd = ...

class LimitMode(Enum):
    Hard = ...   # bounds inside the step: saturation in the null space, task scaling
    Hold = ...   # bounds inside the step: an active set over all levels, no scaling
    Clamp = ...  # each joint of the finished step clipped
    Off = ...

class SolverOptions:
    decomposition: RankDecomposition
    rank_tolerance: float
    absolute_tolerance: float
    max_step_norm: float
    limits: LimitMode
    def __init__(self, decomposition: RankDecomposition = ..., rank_tolerance: float = 1e-9,
                 absolute_tolerance: float = 1e-9, max_step_norm: float = ...,
                 limits: LimitMode = ...) -> None: ...

class IkResult:
    ik_case: IkCase
    rank: int
    clamped: bool
    step_scale: float

class SolveResult:
    ik_case: IkCase
    rank: int
    clamped: bool
    step_scale: float
    dq: Vector  # dtheta (m)
    dx: Vector  # dX = J dtheta (l n)

class Solver:
    """The virtual-arm solver (eq. 11-14) with all its buffers, for J of rows x cols."""
    @overload
    def __init__(self, rows: int, cols: int, options: SolverOptions = ...) -> None: ...
    @overload
    def __init__(self, arms: VirtualArms, options: SolverOptions = ...) -> None: ...
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def options(self) -> SolverOptions: ...
    def solve(self, J: ArrayLike, weights: ArrayLike, dx_desired: ArrayLike,
              u: Optional[ArrayLike] = None) -> SolveResult:
        """One step of eq. (11), (12)/(13), (14): new arrays dq, dx, with the case and rank.
        Wrong sizes or weights <= 0 raise ValueError."""
    def solve_into(self, J: ArrayLike, weights: ArrayLike, dx_desired: ArrayLike, dq: Vector, dx: Vector,
                   u: Optional[ArrayLike] = None) -> int:
        """The same step written into dq (m) and dx (l n), writable float64 arrays; returns the rank p.
        Allocates nothing (J from Kinematics.jacobian is used without a copy)."""
    @property
    def last(self) -> IkResult: ...  # the last solve's case, rank, clamping
    @property
    def ja(self) -> Matrix: ...  # Ja of the last solve (rows x p), copy
    @property
    def jb(self) -> Matrix: ...  # Jb (p x cols), copy

def step_bounds(chain: Chain, q: ArrayLike, dt: float = ...) -> Tuple[Vector, Vector]:
    """(lower, upper): the joint limits at q as bounds on one step dq (velocity limits times dt too)."""

class LevelResult:
    level: int
    rows: int
    ik_case: IkCase  # of the level's projected Jacobian J_k P_{k-1}
    rank: int
    scale: float     # task scaling factor: 1 met as asked, 0 left out to keep the bounds
    null_space_vector: bool

class PrioritySolveResult:
    ik_case: IkCase  # level 1's
    rank: int
    scale: float
    clamped: bool
    levels: List[LevelResult]
    saturated: Any   # per joint: -1 at its lower bound, +1 at its upper, 0 free
    dq: Vector
    dx: Vector

class PrioritySolver:
    """Strict priority levels and hard joint limits on the virtual-arm step."""
    def __init__(self, cols: int, levels: Sequence[int], options: SolverOptions = ...,
                 u_level: int = 0) -> None: ...
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    def solve(self, J: ArrayLike, weights: ArrayLike, dx_desired: ArrayLike, u: Optional[ArrayLike] = None,
              lower: Optional[ArrayLike] = None, upper: Optional[ArrayLike] = None) -> PrioritySolveResult:
        """One step over the levels within lower <= dq <= upper (each default unbounded)."""

# --- obstacles, worlds and the planners (Steps 1-5, eq. 18-21) --------------------

class ObstacleKind(Enum):
    Circle = ...
    Polygon = ...
    Segment = ...
    Polyline = ...

class Obstacle:
    @staticmethod
    def circle(center: ArrayLike, radius: float) -> "Obstacle": ...
    @staticmethod
    def polygon(vertices: ArrayLike) -> "Obstacle": ...   # k x 2
    @staticmethod
    def segment(a: ArrayLike, b: ArrayLike) -> "Obstacle": ...
    @staticmethod
    def polyline(vertices: ArrayLike) -> "Obstacle": ...  # k x 2
    @property
    def kind(self) -> ObstacleKind: ...
    @property
    def points(self) -> Matrix: ...  # k x 2
    @property
    def radius(self) -> float: ...

class Obstacles:
    """Immutable, validated planar obstacles (InputError naming obstacles[i])."""
    def __init__(self, obstacles: Sequence[Obstacle] = ()) -> None: ...
    def __len__(self) -> int: ...
    def __getitem__(self, i: int) -> Obstacle: ...

class ShapeKind(Enum):
    Sphere = ...
    Box = ...
    Capsule = ...
    Cylinder = ...
    Plane = ...
    Mesh = ...
    Cone = ...

class Shape:
    """A 3D obstacle (InputError naming e.g. sphere.radius); meshes come from scenario files."""
    @staticmethod
    def sphere(center: ArrayLike, radius: float) -> "Shape": ...
    @staticmethod
    def box(center: ArrayLike, size: ArrayLike, rotation: ArrayLike = ...) -> "Shape": ...
    @staticmethod
    def capsule(a: ArrayLike, b: ArrayLike, radius: float) -> "Shape": ...
    @staticmethod
    def cylinder(center: ArrayLike, axis: ArrayLike, radius: float, length: float) -> "Shape": ...
    @staticmethod
    def cone(center: ArrayLike, axis: ArrayLike, radius: float, length: float) -> "Shape": ...
    @staticmethod
    def plane(normal: ArrayLike, offset: float) -> "Shape": ...
    @property
    def kind(self) -> ShapeKind: ...

class World:
    """What the planners plan among: planar obstacles, or a spatial arm's collision model among 3D shapes."""
    @staticmethod
    def planar(obstacles: Obstacles, link_radius: float = 0.0, self_collision: bool = True) -> "World": ...
    @staticmethod
    def spatial(arms: VirtualArms, shapes: Sequence[Shape], link_radius: Union[float, Sequence[float]],
                ignore_self_pairs: Sequence[tuple[int, int]] = (), self_collision: bool = True) -> "World":
        """Every link a capsule of link_radius (one value, or one per link) among the shapes;
        ignore_self_pairs (links from 1) are never checked against each other."""
    @property
    def is_spatial(self) -> bool: ...
    @property
    def dim(self) -> int: ...  # 2 or 3
    def clearance(self, arms: VirtualArms, q: ArrayLike) -> float: ...
    def check_path(self, arms: VirtualArms, path: ArrayLike, resolution: float = 0.002) -> "PathCheck": ...

class PathCheck:
    collision_free: bool
    min_clearance: float
    first_bad_piece: int
    checks: int
    timed_out: bool
    nearest: str   # "link 3 to obstacles[2]", "links 2 and 4", or ""
    nearest_at: float

class PlannerOptions:
    """The scenario's `planner:` keys, same names and defaults (docs/PLANNER.md)."""
    search_radius: float
    k_o: float
    k_g: float
    k_i: float
    weight_unit: float
    step: float
    max_point_step: float
    goal_tolerance: float
    margin: float
    max_steps: int
    max_reweights: int
    max_halvings: int
    deadlock_steps: int
    deadlock_progress: float
    stall_steps: int        # 0: off (the paper's planner); the hybrid's local phase: 30
    stall_approach: float
    stall_motion: float
    step_growth: float      # 1: off (the paper's planner); the hybrid's local phase: 2
    self_collision: bool
    link_radius: float
    check_resolution: float
    max_joint_step: float
    posture_gain: float
    posture_step: float
    time_limit: float
    solver: SolverOptions
    def __init__(self, **kwargs: object) -> None: ...
    def validate(self) -> None: ...  # InputError naming planner.<key>

class StepStatus(Enum):
    Moved = ...
    AtGoal = ...
    Blocked = ...
    MarginBlocked = ...
    Numerical = ...
    TimeLimit = ...

class StepResult:
    status: StepStatus
    reweights: int
    halvings: int
    goal_distance: float
    clearance: float
    commanded: float
    rank: int
    frozen: int      # joints Step 5 held still
    blocking: Optional[dict]  # Blocked, MarginBlocked: {"links": (i, j)} or {"link", "obstacle"}, and "clearance"

class Planner:
    """Steps 1-5 one at a time: a PlannerWorkspace for arms in world toward goal (x, y[, z])."""
    def __init__(self, arms: VirtualArms, world: World, goal: ArrayLike, options: PlannerOptions = ...) -> None: ...
    def step(self, q: Vector) -> StepResult:
        """One iteration of Steps 1-5 from q (a writable float64 array, m): on Moved q holds the new joint values.
        Allocates nothing."""
    @property
    def dx_star(self) -> Vector: ...  # view, dX_v* of the last step (eq. 18)
    @property
    def weights(self) -> Vector: ...  # view, diagonal of W (eq. 20-21)

class PlanStatus(Enum):
    Reached = ...
    Deadlock = ...
    Stalled = ...
    Collision = ...
    MarginBlocked = ...
    StepLimit = ...
    StartInCollision = ...
    PathInCollision = ...
    Numerical = ...
    TimeLimit = ...

class PlanResult:
    status: PlanStatus
    reached: bool
    steps: int
    path: Matrix          # (steps + 1) x m
    end_error: float
    min_clearance: float
    reweights: int
    halvings: int
    time_ms: float
    check: PathCheck
    blocking: Optional[dict]  # collision, margin_blocked: the pair (1-based) and its clearance, as JSON's blocked_by
    hint: str              # what frees it ("" otherwise)

class HybridStatus(Enum):
    ReachedLocal = ...
    ReachedGlobal = ...
    StartInCollision = ...
    NoGoalConfiguration = ...
    GlobalFailed = ...
    PathInCollision = ...
    TimeLimit = ...

class Phase:
    name: str
    status: str
    time_ms: float
    waypoints: int

class HybridResult:
    status: HybridStatus
    plan: PlanResult
    phases: list[Phase]
    goal_configurations: int
    used_global: bool
    time_limited: bool

class GlobalAlgorithm(Enum):
    RRTConnect = ...
    PRM = ...
    KPIECE1 = ...
    BiTRRT = ...
    RRT = ...

def plan_local(arms: VirtualArms, world: World, start: ArrayLike, goal: ArrayLike,
               options: PlannerOptions = ...) -> PlanResult:
    """Steps 1-5 until the goal or a stop, then the final path check (GIL released)."""
def plan_null_space(arms: VirtualArms, world: World, start: ArrayLike, goal: ArrayLike,
                    options: PlannerOptions = ...) -> PlanResult:
    """The Maciejewski-Klein baseline with the same limits and tolerances as `options`."""
def plan_hybrid(arms: VirtualArms, world: World, start: ArrayLike, goal: ArrayLike,
                options: PlannerOptions = ..., algorithm: Union[GlobalAlgorithm, str] = "rrt_connect",
                time_limit: float = 5.0, seed: int = 1) -> HybridResult:
    """Local first, then goal configurations and OMPL on a deadlock, then the finish and the shortening."""
def plan_global(arms: VirtualArms, world: World, start: ArrayLike, goal: ArrayLike,
                options: PlannerOptions = ..., algorithm: Union[GlobalAlgorithm, str] = "rrt_connect",
                time_limit: float = 5.0, seed: int = 1) -> HybridResult:
    """OMPL alone toward the same goal configurations (the hybrid with local_first off)."""

# --- simulation (eq. 17, Fig. 4) -----------------------------------------------

class SimulationStatus(Enum):
    GoalReached = ...
    TimeLimit = ...
    NumericalFailure = ...
    Inaccurate = ...
    Collision = ...

class Trajectory:
    t: Vector       # samples
    q: Matrix       # samples x m
    qd: Matrix      # samples x m
    tau: Matrix     # samples x m
    points: Matrix  # samples x (d n): x, y (, z) of every point, the end-point last

class SimulationResult:
    status: SimulationStatus
    reached: bool
    time: float
    time_to_goal: float
    end_error: float
    min_clearance: float
    peak_speed: float
    peak_torque: float
    periods: int
    warnings: list[str]
    final_q: Vector
    trajectory: Trajectory

class Simulation:
    """Immutable controller and options of a scenario's `simulation:` block (Scenario.simulation())."""
    @property
    def arms(self) -> VirtualArms: ...
    def run(self, start: ArrayLike) -> SimulationResult:
        """The whole run from start at rest (GIL released)."""

# --- files: scenarios, requests, and the command line's results -----------------

class Scenario:
    """A scenario file (docs/FORMAT.md), read and validated."""
    @property
    def name(self) -> str: ...
    @property
    def arms(self) -> VirtualArms: ...
    @property
    def start(self) -> Vector: ...
    @property
    def goal(self) -> Vector: ...        # 3 (planar: z = 0)
    @property
    def spatial(self) -> bool: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def obstacles(self) -> Obstacles: ...  # planar obstacles (empty for a spatial arm)
    def world(self) -> World: ...          # the planar world of `planner:`, or the spatial scene
    def planner_options(self, hybrid: bool = False) -> PlannerOptions: ...
    def simulation(self) -> Simulation: ...    # the `simulation:` block (InputError naming simulation.<key>)

class SolveRequest:
    """A `varm solve` request, read and validated."""
    @property
    def arms(self) -> VirtualArms: ...
    q: Vector
    dx: Vector
    weights: Vector
    u: Vector
    solver: SolverOptions
    force: Vector  # empty when absent

# varm.load_scenario(source) and varm.load_solve_request(source) (a dict or a path) are in varm/__init__.py,
# with varm.solve, varm.ik, varm.plan and varm.simulate.
def _load_scenario(text: Optional[str], source: str) -> Scenario: ...
def _load_moveit_json(arm_text: Optional[str], arm_source: str, scene: str, request: str) -> str: ...
def _load_solve_request(text: Optional[str], source: str) -> SolveRequest: ...
def _solve_json(text: Optional[str], source: str) -> str: ...
def _ik_json(text: Optional[str], source: str) -> tuple[str, bool]: ...  # JSON lines, batch (`targets:`)
def _plan_json(text: Optional[str], source: str, planner: str, global_planner: str, time_limit: float,
               seed: int) -> tuple[str, list[str]]: ...
def _simulate_json(text: Optional[str], source: str) -> tuple[str, list[str]]: ...
