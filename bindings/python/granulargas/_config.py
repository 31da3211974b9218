# SPDX-License-Identifier: GPL-3.0-or-later
"""The enums of the C interface, the configuration (Config) and the small
result records (Stats, Sample, CollisionModel, Fit)."""
import ctypes
import enum
from ctypes import byref, sizeof
from dataclasses import dataclass
from typing import Any, Dict, Generic, List, NamedTuple, Optional, Type, TypeVar, overload

import numpy as np

from . import _args
from . import _capi as C
from ._capi import lib
from ._errors import ArgumentTypeError, FieldError, Status, check


class RotationPolicy(enum.IntEnum):
    """gg_rotation_policy: what the Deltour-Barrat rotation does when the
    rotated relative velocity would make the pair approach again."""
    ROTATE_ANYWAY = 0
    RESAMPLE = 1
    SKIP = 2


class RotationDraws(enum.IntEnum):
    """gg_rotation_draws: where the rotation angles come from: one stream in
    the order collisions are processed (STREAM), or a function of the seed,
    the pair's ids and the collision time (KEYED: a different trajectory,
    statistically the same gas; docs/model.md)."""
    STREAM = 0
    KEYED = 1


class Drive(enum.IntEnum):
    """gg_drive_kind: when energy is injected."""
    NONE = 0
    PERIODIC = 1
    POISSON = 2
    THERMOSTAT = 3


class KickDistribution(enum.IntEnum):
    """gg_kick_distribution: the velocity increment of one disk at a kick."""
    UNIFORM = 0
    GAUSSIAN = 1


class ComPolicy(enum.IntEnum):
    """gg_com_policy: what happens to the centre-of-mass velocity."""
    SUBTRACT = 0
    FREE = 1


class InitPositions(enum.IntEnum):
    """gg_init_positions: how the disks are placed at creation."""
    RANDOM = 0
    SQUARE_LATTICE = 1
    HEX_LATTICE = 2
    COMPRESSED = 3


class RestitutionLaw(enum.IntEnum):
    """gg_restitution_law: where a collision's normal restitution comes from."""
    CONSTANT = 0
    VISCOELASTIC = 1
    HOST = 2


class InitVelocities(enum.IntEnum):
    """gg_init_velocities: the velocities at creation."""
    MAXWELL = 0
    AT_REST = 1


class Boundary(enum.IntEnum):
    """gg_boundary: what bounds the box along one axis (docs/walls.md)."""
    PERIODIC = 0
    WALLS = 1


class Wall(enum.IntEnum):
    """gg_wall: which wall vibrates (docs/walls.md)."""
    NONE = 0
    X_LOW = 1
    X_HIGH = 2
    Y_LOW = 3
    Y_HIGH = 4


class VibrationPath(enum.IntEnum):
    """gg_vibration_path: the vibrating wall's path, inward by A (1 + f(phase + omega t))
    (docs/walls.md)."""
    SINE = 0
    SAWTOOTH = 1


class Frame(enum.IntEnum):
    """gg_frame: the frame velocities are reported in."""
    LAB = 0
    COM = 1


class Window(enum.IntEnum):
    """gg_window: the window of spectra."""
    HANN = 0
    RECTANGULAR = 1


class Kind(enum.IntEnum):
    """gg_measure_kind: one built-in measurement per figure of the paper."""
    ENERGY = 1
    COLLISION_RATE = 2
    SNAPSHOTS = 3
    DISSIPATION_PLACES = 4
    VELOCITY = 5
    CORRELATIONS = 6
    STRUCTURE = 7
    DISSIPATED_ENERGY = 8
    TRACERS = 9
    REPEATS = 10
    PLACE_WINDOWS = 11
    SPECIES = 12
    PROFILE = 13


class WallEventFlags(enum.IntFlag):
    """gg_wall_event_flags: bits of a wall event's `flags`."""
    ELASTIC = 1
    MOVING = 2


class CollisionFlags(enum.IntFlag):
    """gg_collision_flags: bits of a detailed record's `flags`."""
    REPEAT = 1
    LEAVES_APPROACHING = 2
    TC_ELASTIC = 4
    ANGLE_REDRAWN = 8


T = TypeVar("T")


class Field(Generic[T]):
    """One field of a C struct as a typed, checked attribute: assigning
    converts the value strictly (TypeError or ValueError naming the field)."""

    def __init__(self, kind: str, doc: str, enum_type: Optional[Type[enum.IntEnum]] = None) -> None:
        self.kind = kind          # "int32", "int64", "uint64", "real" or "enum"
        self.enum_type = enum_type
        self.__doc__ = doc
        self.name = ""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    @overload
    def __get__(self, obj: None, objtype: Optional[type] = None) -> "Field[T]": ...

    @overload
    def __get__(self, obj: object, objtype: Optional[type] = None) -> T: ...

    def __get__(self, obj, objtype=None):
        if obj is None:
            return self
        value = getattr(obj._raw, self.name)
        if self.enum_type is not None:
            try:
                return self.enum_type(value)
            except ValueError:
                return value
        return value

    def convert(self, value: Any, where: str) -> Any:
        name = f"{where}{self.name}"
        if self.kind == "real":
            return _args.real(value, name)
        if self.kind == "enum":
            return int(_args.member(value, self.enum_type, name))
        bounds = {"uint64": _args.UINT64, "int32": _args.INT32}.get(self.kind, _args.INT64)
        return _args.integer(value, name, bounds)

    def __set__(self, obj: Any, value: Any) -> None:
        obj._set(self.name, self.convert(value, ""))


class Config:
    """Everything that defines a simulation: the fields of gg_config, from
    the library's defaults (the paper's Fig. 1 system with m = 1).

        cfg = Config(mass=2.0, seed=7, rotation_policy=RotationPolicy.RESAMPLE)
        cfg.restitution = 0.5
        Config.fields()        # the names, in the C struct's order

    Values are checked for their type and their C type's range when set (a
    TypeError or ValueError naming the field); the library checks the rest
    when a Sim is created. Exactly one of `diameter` and `area_fraction` is
    given: setting one to a non-zero value zeroes the other. Enum fields
    take the enum, its value or its name ("resample"). Copies (copy, pickle,
    replace()) are independent."""

    __slots__ = ("_raw",)

    n_particles = Field[int]("int64", "N >= 1, the number of disks. Default 1024.")
    box_length = Field[float]("real", "L > 0, the side of the periodic square box. Default 1.")
    diameter = Field[float]("real", "sigma > 0, or 0 to derive it from area_fraction. Default 0.")
    area_fraction = Field[float]("real", "phi in (0, pi/(2 sqrt 3)], or 0 to derive it from diameter. "
                                         "Default 0.16.")
    mass = Field[float]("real", "m > 0, the mass of every disk. Default 1 (the paper's is 2).")
    restitution = Field[float]("real", "R in [0, 1]. Default 0.8.")
    rotation_max = Field[float]("real", "theta_max in radians, in [0, pi]; 0 turns the rotation off. "
                                        "Default 5 degrees.")
    rotation_policy = Field[RotationPolicy]("enum", "A RotationPolicy. Default ROTATE_ANYWAY.", RotationPolicy)
    drive = Field[Drive]("enum", "A Drive. Default PERIODIC.", Drive)
    kick_period = Field[float]("real", "T > 0, the kick period (mean spacing for POISSON). Default 0.002.")
    kick_amplitude = Field[float]("real", "dV >= 0, the kick amplitude (velocity). Default 0.001.")
    kick_distribution = Field[KickDistribution]("enum", "A KickDistribution. Default UNIFORM.", KickDistribution)
    com_policy = Field[ComPolicy]("enum", "A ComPolicy. Default SUBTRACT.", ComPolicy)
    init_positions = Field[InitPositions]("enum", "An InitPositions. Default RANDOM.", InitPositions)
    init_velocities = Field[InitVelocities]("enum", "An InitVelocities. Default MAXWELL.", InitVelocities)
    init_kT = Field[float]("real", "kT >= 0 of the initial Maxwellian (energy). Default 1e-3.")
    seed = Field[int]("uint64", "Seed of all random streams, in [0, 2^64). Default 1.")
    tc_time = Field[float]("real", "The TC model's time (Luding and McNamara); 0 turns it off. Default 0.")
    tangential_restitution = Field[float]("real", "beta in [-1, 1] of rough disks; -1 is smooth (no spin), "
                                                  "+1 perfectly rough. Default -1.")
    restitution_law = Field[RestitutionLaw]("enum", "A RestitutionLaw. Default CONSTANT.", RestitutionLaw)
    viscoelastic_delta = Field[float]("real", "delta >= 0 of the VISCOELASTIC law, in velocity^(-1/5). "
                                              "Default 0.")
    inertia = Field[float]("real", "q = I / (m r^2) in (0, 1] of every disk; matters only for rough disks. "
                                   "Default 0.5.")
    boundary_x = Field[Boundary]("enum", "A Boundary for the x axis. Default PERIODIC.", Boundary)
    boundary_y = Field[Boundary]("enum", "A Boundary for the y axis. Default PERIODIC.", Boundary)
    wall_restitution = Field[float]("real", "e_w in [0, 1], the walls' normal restitution. Default 1.")
    wall_elastic_speed = Field[float]("real", "Impacts on a wall slower than this are elastic; 0 = off. "
                                              "Default 0.")
    gravity_x = Field[float]("real", "g_x, nonzero only along an axis with walls. Default 0.")
    gravity_y = Field[float]("real", "g_y, nonzero only along an axis with walls. Default 0.")
    vibrating_wall = Field[Wall]("enum", "The Wall that vibrates, inward by A (1 + sin(phase + omega t)). "
                                         "Default NONE.", Wall)
    vibration_path = Field[VibrationPath]("enum", "The vibrating wall's VibrationPath: SINE, or SAWTOOTH "
                                                  "(inward at A omega / pi, then back at once). Default SINE.",
                                          VibrationPath)
    vibration_amplitude = Field[float]("real", "A >= 0 of the vibrating wall (length). Default 0.")
    vibration_frequency = Field[float]("real", "omega >= 0 of the vibrating wall (radians / time). Default 0.")
    vibration_phase = Field[float]("real", "The vibrating wall's phase at t = 0 (radians). Default 0.")
    threads = Field[int]("int32", "Threads the kicks run on, in [1, GG_MAX_THREADS]; the trajectory is the same "
                                "bits for every count (not kept in checkpoints). Default 1.")
    rotation_draws = Field[RotationDraws]("enum", "Where the rotation angles come from, a RotationDraws: STREAM, "
                                                  "or KEYED (by the pair's ids and the collision time, independent "
                                                  "of the order of events). Fixed at creation. Default STREAM.",
                                          RotationDraws)
    shear_rate = Field[float]("real", "gamma_dot >= 0 of Lees-Edwards shear (1 / time; docs/shear.md). "
                              "Default 0 (the periodic box).")
    wall_tangential_restitution = Field[float]("real", "beta_w in [-1, 1], the walls' tangential restitution "
                                                       "(docs/walls.md): -1 smooth walls, +1 perfectly rough; "
                                                       "other values keep every disk's spin. Default -1.")

    def __init__(self, **fields: Any) -> None:
        raw = C.gg_config()
        check(lib.gg_config_default(byref(raw), sizeof(raw)))
        object.__setattr__(self, "_raw", raw)
        for k, v in fields.items():
            self._field(k).__set__(self, v)

    @classmethod
    def fields(cls) -> List[str]:
        """The field names, in the order of the C struct."""
        return [f for f, _ in C.gg_config._fields_ if f not in ("struct_size", "reserved0", "reserved1")]

    @classmethod
    def _field(cls, name: str) -> Field:
        f = cls.__dict__.get(name)
        if not isinstance(f, Field):
            raise FieldError(Status.ERR_INVALID_ARGUMENT,
                             f"gg_config has no field {name!r}; its fields are {', '.join(cls.fields())}")
        return f

    def __setattr__(self, name: str, value: Any) -> None:
        self._field(name).__set__(self, value)

    def _set(self, name: str, value: Any) -> None:
        setattr(self._raw, name, value)
        if name == "diameter" and value:
            self._raw.area_fraction = 0.0
        elif name == "area_fraction" and value:
            self._raw.diameter = 0.0

    @classmethod
    def _from_bytes(cls, data: bytes) -> "Config":
        c = cls()
        ctypes.memmove(byref(c._raw), data, sizeof(c._raw))
        return c

    def _bytes(self) -> bytes:
        return bytes(memoryview(self._raw).cast("B"))

    def replace(self, **fields: Any) -> "Config":
        """A copy with some fields changed."""
        c = Config._from_bytes(self._bytes())
        for k, v in fields.items():
            setattr(c, k, v)
        return c

    def as_dict(self) -> Dict[str, Any]:
        """The fields as a dict (enums as their IntEnum)."""
        return {f: getattr(self, f) for f in self.fields()}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Config) and self._bytes() == other._bytes()

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __copy__(self) -> "Config":
        return Config._from_bytes(self._bytes())

    def __deepcopy__(self, memo: Dict[int, Any]) -> "Config":
        return self.__copy__()

    def __reduce__(self):
        return (Config._from_bytes, (self._bytes(),))

    def __dir__(self) -> List[str]:
        return sorted(set(object.__dir__(self)) | set(self.fields()))

    def __repr__(self) -> str:
        return "Config(" + ", ".join(f"{k}={v!r}" for k, v in self.as_dict().items()) + ")"


def as_config(config: Any, fields: Dict[str, Any]) -> Config:
    """`config` (a Config or None for the defaults) with `fields` changed."""
    if config is not None and not isinstance(config, Config):
        raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                f"config must be a granulargas.Config, not {type(config).__name__}")
    return (config or Config()).replace(**fields)


class Stats(NamedTuple):
    """gg_stats: counters and energies (energies (1/2) m v^2, with the mass
    of the configuration)."""
    time: float
    n_particles: int
    collisions: int
    kicks: int
    events: int
    cell_crossings: int
    stale_events: int
    kinetic_energy: float
    kinetic_energy_com: float
    energy_injected: float
    energy_dissipated: float
    initial_kinetic_energy: float
    roundoff_contacts: int
    repeat_collisions: int
    rotational_energy: float
    wall_collisions: int = 0
    energy_dissipated_walls: float = 0.0
    energy_injected_walls: float = 0.0
    potential_energy: float = 0.0
    energy_injected_shear: float = 0.0


class Sample(NamedTuple):
    """gg_sample_event: the sample time and its index k (t = t0 + k dt)."""
    time: float
    index: int


@dataclass
class CollisionModel:
    """gg_collision_model: the collision rule of a live simulation."""
    restitution: float
    rotation_max: float
    rotation_policy: RotationPolicy
    tc_time: float
    tangential_restitution: float = -1.0
    restitution_law: RestitutionLaw = RestitutionLaw.CONSTANT
    viscoelastic_delta: float = 0.0


@dataclass
class Fit:
    """A fit's parameters, their standard errors, chi^2 per degree of
    freedom and the degrees of freedom."""
    params: np.ndarray
    errors: np.ndarray
    chi2_dof: float
    dof: int
