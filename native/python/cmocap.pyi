# Type stubs for the cmocap extension module. Each area keeps its part in its own headed block.
from typing import Callable, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike

# ---------------------------------------------------------------------------------------------------------
# Rigs (native/python/bind_rig.cpp; docs/api.md "Rigs"). Quaternions are [w, x, y, z]; angles are radians
# unless a name says degrees. Segments may be given by name or index, supersegments too.
# ---------------------------------------------------------------------------------------------------------
SegmentRef = Union[str, int]

class Pose:
    """Root translation (3,) and one state rotation per segment, (S, 4) [w, x, y, z]."""

    root_translation: np.ndarray
    rotations: np.ndarray
    @overload
    def __init__(self, segment_count: int) -> None: ...
    @overload
    def __init__(self, root_translation: ArrayLike, rotations: ArrayLike) -> None: ...
    def __len__(self) -> int: ...
    def copy(self) -> "Pose": ...

class Rig:
    """The constant hierarchical model read from a rig file (docs/formats.md)."""

    @staticmethod
    def load(path: str) -> "Rig": ...
    @staticmethod
    def from_json(text: str) -> "Rig": ...
    def to_json(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def units(self) -> str: ...
    @property
    def segment_count(self) -> int: ...
    def __len__(self) -> int: ...
    @property
    def segment_names(self) -> list[str]: ...
    @property
    def parents(self) -> list[int]: ...
    @property
    def lengths(self) -> np.ndarray: ...  # (S,)
    @property
    def offsets(self) -> np.ndarray: ...  # (S, 3)
    @property
    def rotations(self) -> np.ndarray: ...  # (S, 4) default rotations
    @property
    def default_transforms(self) -> np.ndarray: ...  # (S, 4, 4)
    @property
    def supersegments(self) -> list[dict]: ...  # {'name', 'segments', 'mode', 'weights'}
    def index(self, name: str) -> int: ...
    def limit(self, segment: SegmentRef) -> Optional[dict]: ...
    def shape(self, segment: SegmentRef) -> list[dict]: ...
    def rest_pose(self) -> Pose: ...
    def forward_kinematics(self, pose: Pose) -> np.ndarray: ...  # (S, 4, 4)
    def axis_endpoints(self, pose: Pose) -> np.ndarray: ...  # (S, 4, 3): head, X end, tail, Z end
    def within_limit(self, segment: SegmentRef, rotation: ArrayLike) -> bool: ...
    def project_to_limit(self, segment: SegmentRef, rotation: ArrayLike) -> np.ndarray: ...
    def pose_within_limits(self, pose: Pose) -> list[bool]: ...
    def project_pose_to_limits(self, pose: Pose) -> Pose: ...
    def distribute_rotation(self, supersegment: SegmentRef, pose: Pose, axis: ArrayLike, angle: float,
                            enforce_limits: bool = False) -> Pose: ...
    def solve_ik(self, supersegment: SegmentRef, pose: Pose, target: ArrayLike, max_iterations: int = 500,
                 tolerance: float = 1e-9, enforce_limits: bool = True) -> tuple[Pose, float, int]: ...

EulerOrder = Literal["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]

def quat_from_euler(order: EulerOrder, angles: ArrayLike) -> np.ndarray: ...
def euler_from_quat(order: EulerOrder, rotation: ArrayLike) -> np.ndarray: ...
def swing_twist(rotation: ArrayLike) -> tuple[np.ndarray, float]: ...
# ------------------------------------------------------------------------------------------ end of Rigs ---

# ---------------------------------------------------------------------------------------------------------
# Solving (native/python/bind_solve.cpp; docs/api.md "Solving"). Motions are rotations (F, S, 4) [w, x, y, z]
# and root translations (F, 3); contour points are pixels (x right, y down, (0, 0) the top-left pixel centre).
# ---------------------------------------------------------------------------------------------------------
import enum

class SensorFit(enum.Enum):
    AUTO = ...
    HORIZONTAL = ...
    VERTICAL = ...

class Projection(enum.Enum):
    PERSPECTIVE = ...
    ORTHOGRAPHIC = ...

class Camera:
    def __init__(self, projection: Projection = ..., focal_length_mm: float = 50.0, ortho_scale: float = 6.0,
                 sensor_width_mm: float = 36.0, sensor_height_mm: float = 24.0, sensor_fit: SensorFit = ...,
                 shift_x: float = 0.0, shift_y: float = 0.0, resolution: tuple[int, int] = (1920, 1080),
                 pixel_aspect: tuple[float, float] = (1.0, 1.0), poses: ArrayLike = ...) -> None: ...
    @staticmethod
    def paper_orthographic(width: int, height: int, pixels_per_unit: float) -> "Camera": ...
    @property
    def pose_count(self) -> int: ...
    def project(self, points: ArrayLike, frame: int = 0) -> np.ndarray: ...  # (N, 3) -> (N, 2)

class Anchors:
    def __init__(self, rig: Rig, frame: int, segments: ArrayLike, local: ArrayLike,
                 sides: Optional[ArrayLike] = None, along: Optional[ArrayLike] = None) -> None: ...
    frame: int
    @property
    def segments(self) -> np.ndarray: ...  # (N,) int
    @property
    def local(self) -> np.ndarray: ...  # (N, 3)
    @property
    def sides(self) -> np.ndarray: ...  # (N,) int: +1 / -1 outline anchor, 0 fixed
    @property
    def along(self) -> np.ndarray: ...  # (N,) outline anchors' height along the segment
    def __len__(self) -> int: ...

class AnchorDepth(enum.Enum):
    AXIS = ...
    SURFACE = ...
    OUTLINE = ...  # the default

def anchor_contour(rig: Rig, pose: Pose, camera: Camera, frame: int, points: ArrayLike,
                   segment: Optional[str] = None, supersegment: Optional[str] = None,
                   depth: AnchorDepth = ...) -> Anchors: ...

class PullType(enum.Enum):
    TRANSLATION = ...
    IMAGE_PLANE = ...
    EULER_X = ...
    EULER_Y = ...
    EULER_Z = ...
    OUT_OF_PLANE = ...

class PullScope(enum.Enum):
    OWN = ...
    SUPERSEGMENT = ...
    DISTAL = ...

class ContourSetup:
    def __init__(self, anchors: list[Anchors], pull: PullType = ..., scope: PullScope = ...,
                 distal_from: Optional[str] = None, ik_supersegment: Optional[str] = None, weight: float = 1.0,
                 name: str = "") -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def pull(self) -> PullType: ...
    @property
    def scope(self) -> PullScope: ...

class SolveMethod(enum.Enum):
    INTERPOLATION = ...
    PULL = ...
    LEAST_SQUARES = ...

class RobustLoss(enum.Enum):
    NONE = ...
    HUBER = ...
    CAUCHY = ...

class KeyInterpolation(enum.Enum):
    LINEAR = ...
    SMOOTH = ...

class FilterKind(enum.Enum):
    GAUSSIAN = ...
    BUTTERWORTH = ...

class PullSettings:
    max_sweeps: int
    tolerance_px: float

class LeastSquaresSettings:
    max_iterations: int
    prior_weight: float
    translation_prior_weight: float
    depth_prior_weight: float
    smoothness_weight: float
    loss: RobustLoss
    loss_scale_px: float
    tolerance: float
    solve_root_translation: bool
    distribute_supersegments: bool
    adapt_prior_to_noise: bool
    prior_deviation_rad: float
    min_adapted_weight: float

class FilterSettings:
    kind: FilterKind
    sigma_frames: float
    cutoff: float
    rotations: bool
    root_translation: bool

class FootContactSettings:
    enabled: bool
    feet: list[int]
    ground_height: float
    height_tolerance: float
    speed_tolerance: float
    min_frames: int

class SolveSettings:
    method: SolveMethod
    interpolation: KeyInterpolation
    pull: PullSettings  # nested settings are copies: assign them back after editing
    least_squares: LeastSquaresSettings
    filter: bool
    filter_settings: FilterSettings
    foot_contact: FootContactSettings

class Solver:
    def __init__(self, rig: Rig, camera: Camera, contours: list[ContourSetup]) -> None: ...
    def solve_motion(self, key_frames: list[int], key_rotations: ArrayLike, key_translations: ArrayLike,
                     first_frame: int, points: list[ArrayLike], settings: SolveSettings = ...
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...
    def solve_frame(self, frame: int, points: list[ArrayLike], start: Pose, prior: Pose,
                    previous: Optional[Pose] = None, settings: SolveSettings = ...) -> tuple[Pose, float]: ...
    def anchor_rms(self, frame: int, points: list[ArrayLike], pose: Pose) -> float: ...
    def project_anchors(self, frame: int, pose: Pose) -> list[np.ndarray]: ...  # one (N_c, 2) per contour

def solve_motion(rig: Rig, camera: Camera, contours: list[ContourSetup], key_frames: list[int],
                 key_rotations: ArrayLike, key_translations: ArrayLike, first_frame: int, points: list[ArrayLike],
                 settings: SolveSettings = ...) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...
def interpolate_key_frames(key_frames: list[int], key_rotations: ArrayLike, key_translations: ArrayLike,
                           first_frame: int, frame_count: int, mode: KeyInterpolation = ...
                           ) -> tuple[np.ndarray, np.ndarray]: ...
def filter_motion(rotations: ArrayLike, translations: ArrayLike, settings: FilterSettings
                  ) -> tuple[np.ndarray, np.ndarray]: ...
def clean_up_foot_contacts(rig: Rig, rotations: ArrayLike, translations: ArrayLike, settings: FootContactSettings
                           ) -> tuple[np.ndarray, np.ndarray, int]: ...
# --------------------------------------------------------------------------------------- end of Solving ---

# ---------------------------------------------------------------------------------------------------------
# Frames and feature images (native/python/bind_images.cpp; docs/api.md "Frames", "Feature images").
# Images are (H, W) or (H, W, C) numpy arrays, uint8 BGR or float32; frame indices count from 0.
# ---------------------------------------------------------------------------------------------------------
Image = npt.NDArray[np.uint8]
FloatImage = npt.NDArray[np.float32]


class FeatureImageSettings:
    """Frame -> feature image: channel, normalize, contrast/brightness, invert, blur, edges, in that order."""
    channel: str        # "grey", "hue", "saturation", "value", "red", "green", "blue"
    normalize: bool     # stretch min..max to 0..1
    contrast: float     # gain about mid-grey
    brightness: float   # offset, full-scale units
    invert: bool
    blur_sigma: float   # Gaussian sigma, px (0 = none)
    edges: str          # "none", "gradient", "canny"
    canny_low: float    # full-scale units per px
    canny_high: float
    def __init__(self, channel: str = "grey", normalize: bool = False, contrast: float = 1.0,
                 brightness: float = 0.0, invert: bool = False, blur_sigma: float = 0.0, edges: str = "none",
                 canny_low: float = 0.05, canny_high: float = 0.15) -> None: ...
    def to_dict(self) -> dict: ...


class GvfSettings:
    """Gradient vector flow: diffusion weight mu in (0, 0.25], iterations per level, pyramid levels."""
    mu: float
    iterations: int
    levels: int
    def __init__(self, mu: float = 0.2, iterations: int = 40, levels: int = 4) -> None: ...


class FrameProvider:
    """Random access to the frames of a clip: 8-bit BGR frames of one size, indexed from 0."""
    @property
    def frame_count(self) -> int: ...
    @property
    def frame_size(self) -> Tuple[int, int]: ...  # (width, height)
    def __len__(self) -> int: ...
    def frame(self, index: int) -> Image: ...  # (H, W, 3) BGR copy; IndexError outside the clip
    def grey(self, index: int) -> Image: ...   # (H, W)
    def feature(self, index: int, settings: FeatureImageSettings = ...) -> FloatImage: ...  # (H, W) in [0, 1]
    def gvf(self, index: int, settings: FeatureImageSettings = ..., gvf: GvfSettings = ...
            ) -> Tuple[FloatImage, FloatImage]: ...  # (u, v)


class InMemoryFrames(FrameProvider):
    def __init__(self, images: Sequence[Image], cache_bytes: int = 268435456) -> None: ...


class VideoFrames(FrameProvider):
    """A movie (FFmpeg), a printf pattern of numbered images or a folder of images, behind an LRU cache."""
    def __init__(self, path: str, cache_bytes: int = 268435456) -> None: ...  # OSError naming the path
    @property
    def path(self) -> str: ...
    @property
    def fps(self) -> float: ...  # 0.0 for image sequences
    cache_bytes: int
    def cache_stats(self) -> dict: ...  # capacity_bytes, used_bytes, entries, hits, misses
    def clear_cache(self) -> None: ...


def feature_image(image: npt.ArrayLike, settings: FeatureImageSettings = ...) -> FloatImage: ...
def gradient_vector_flow(edge_map: FloatImage, settings: GvfSettings = ...) -> Tuple[FloatImage, FloatImage]: ...
def write_image(path: str, image: npt.ArrayLike) -> None: ...  # float32 taken as [0, 1]; OSError on failure
# ------------------------------------------------------------------------ end of Frames and feature images ---


# ---------------------------------------------------------------------------------------------------------
# Contour tracking (native/python/bind_tracking.cpp; docs/api.md "Tracking"). Frame sources are above.
# ---------------------------------------------------------------------------------------------------------
Points = npt.ArrayLike  # (N, 2) real numbers, pixels: x right, y down, (0, 0) the centre of the top-left pixel


class SnakeSettings:
    """The paper's snake, solved semi-implicitly. Units: px and iterations."""
    elasticity: float            # dimensionless, default 0.02
    stiffness: float             # dimensionless, default 0.05
    rest_shape: bool             # default True
    edge_weight: float           # px^2 per iteration, default 2.0
    edge_sigma: float            # px, default 1.5
    edge_contrast: float         # grey levels per px, default 40
    gradient_vector_flow: bool   # default False
    gvf_mu: float                # default 0.2
    gvf_iterations: int          # default 60
    normal_external_only: bool   # default True
    gravity: Tuple[float, float] # px per iteration, default (0, 0)
    step: float                  # default 1.0
    iterations: int              # default 20
    fixed_ends: bool             # open contours, default False
    def __init__(self) -> None: ...


class TrackSettings:
    """Per-contour tracking settings (see docs/api.md, Tracking). A value outside what its field can be (NaN, a
    negative size, a share above 1) raises ValueError naming it when tracking starts."""
    working_size: int            # px (longer side tracked on; px settings are its pixels; 0: clip's), default 960
    min_working_size: int        # px (shorter clips scaled up to it, motion on their own px; 0: never), default 854
    max_spacing: float           # px, default 0 (no limit; 8: points added between farther ones for the tracking)
    predict_motion: bool         # default True
    lk_window: int               # px, default 11
    lk_levels: int               # default 3
    lk_iterations: int           # per pyramid level at most, default 10
    lk_epsilon: float            # px, default 0.01
    max_corners: int             # default 200
    fb_threshold: float          # px, default 1.0
    coarse_match_below: float    # share of the corners, default 0.3 (fewer checking back: the coarse match runs)
    coarse_match_reach: int      # px each way, default 128 (0: never; fast motion)
    ransac_threshold: float      # px, default 2.0
    feature_band: float          # px, default 15 (open contours)
    local_radius: float          # fraction of the bounding-box diagonal, default 0.2
    segment: bool                # default True
    graph_cut: bool              # default False (boundary search); True: GrabCut
    search_range: float          # px, default 15
    search_refine_range: float   # px, default 5 (0: one pass)
    search_refine_passes: int    # count, default 2
    search_edge_weight: float    # dimensionless, default 3
    search_edge_contrast: float  # grey levels per px, default 40
    search_prior_weight: float   # 1/px^2, default 0.02
    search_smoothness: float     # 1/px^2, default 0.3
    search_depth: float          # px, default 12 (0: the whole search range)
    grow_reach: float            # fraction of the bounding-box diagonal, default 0.1 (0: no region growth)
    grow_threshold: float        # nats, default 1.0
    grow_min_area: float         # fraction of the enclosed area, default 0.01
    grow_every_frame: bool       # default True
    reacquire_ratio: float       # dimensionless in (0, 1), default 0.8 (0: off)
    reacquire_frames: int        # frames, default 30 (0: no limit)
    follow_brightness: bool      # default True
    colour_band: float           # px, default 25
    background_update: float     # in [0, 1], default 0.5
    local_colours: bool          # default True: each part's own object colours in the boundary search
    stretch_colours: bool        # default True: faded colours stretched away from grey before they are binned
    segment_band: float          # px, default 12
    grabcut_iterations: int      # default 2
    segment_max_pixels: float    # pixels, default 150000
    spacing_weight: float        # dimensionless, default 5
    even_spacing: float          # 0..1, default 1
    segment_tolerance: float     # px, default 0
    min_agreement: float         # IoU in [0, 1], default 0.5
    snake: bool                  # default True
    snake_settings: SnakeSettings
    def __init__(self) -> None: ...


Frames = Union[FrameProvider, Sequence[npt.NDArray[np.uint8]]]


def resample_contour(points: Points, count: int, closed: bool = True) -> npt.NDArray[np.float64]: ...
def extrapolate_contour(points_a: Points, frame_a: int, points_b: Points, frame_b: int,
                        target: int) -> npt.NDArray[np.float64]: ...
def interpolate_contour(points_a: Points, frame_a: int, points_b: Points, frame_b: int,
                        target: int) -> npt.NDArray[np.float64]: ...
def relax_snake(points: Points, image: npt.NDArray[np.uint8], closed: bool = True,
                settings: SnakeSettings = ...) -> npt.NDArray[np.float64]: ...
# A frame that cannot be read while tracking (IndexError: a movie cut short; OSError: an unreadable image) stops
# track_contour / track_contours there: the error is raised with what was tracked by then as `error.results`.
def track_contour(frames: Frames, start_frame: int, points: Points, end_frame: int,
                  keys: Optional[dict] = None, closed: bool = True, settings: Optional[TrackSettings] = None,
                  progress: Optional[Callable[[int, int], Optional[bool]]] = None
                  ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.bool_]]: ...
def track_step(frames: Frames, from_frame: int, to_frame: int, points: Points, previous: Optional[Points] = None,
               closed: bool = True, settings: Optional[TrackSettings] = None
               ) -> Tuple[npt.NDArray[np.float64], float, npt.NDArray[np.bool_]]: ...

TrackResult = Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.bool_]]  # as track_contour
FrameResult = Tuple[npt.NDArray[np.float64], float, npt.NDArray[np.bool_]]                 # as track_step


# Several contours together, per-frame work shared, contours in parallel. Each dict: {"points", "start_frame",
# "end_frame", optional "keys", "closed", "settings", "follow"}; result k == track_contour of contour k alone,
# except for a contour with "follow": j (an index): its motion prediction is contour j's motion.
def track_contours(frames: Frames, contours: Sequence[dict],
                   progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> List[TrackResult]: ...


class FrameTracker:
    """Interactive tracking of several contours, one frame per advance(). Contour dicts: {"points" (N, 2) at
    start_frame, optional "closed" (default True), "settings", "follow" (as in track_contours)}."""
    def __init__(self, frames: Frames, start_frame: int, end_frame: int, contours: Sequence[dict]) -> None: ...
    start_frame: int
    end_frame: int
    frame: int                   # where the contours are: start_frame, then each frame advanced to
    done: bool                   # frame == end_frame
    def __len__(self) -> int: ...
    def advance(self) -> List[FrameResult]: ...            # IndexError when done; releases the GIL
    def set_points(self, index: int, points: Points) -> None: ...  # a correction at the current frame
    def points(self, index: int) -> npt.NDArray[np.float64]: ...  # where tracking goes on from (outside points unclamped)


def set_num_threads(count: int) -> None: ...  # OpenCV's (and the tracker's) threads, process-wide; <0: default
def get_num_threads() -> int: ...
