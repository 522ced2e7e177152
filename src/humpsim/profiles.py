"""Hump geometry: longitudinal profiles z(x) and their derivatives.

Every profile is a hump of height ``height_m`` and length ``length_m`` on a flat road: x runs
along the direction of travel from the hump's leading edge (x = 0) to its trailing edge
(x = L), and z = 0 outside [0, L]. ``derivatives(x)`` returns z [m], z' [-], z'' [1/m] and
z''' [1/m^2], vectorised over x. ``continuity`` is the order to which the profile meets the
road: 0 (slope jump, e.g. the parabola), 1 (curvature jump, e.g. the cosine hump), 2
(curvature-continuous, the seed paper's recommendation).

References
----------
.. [1] A. N. Mazumder, "Curvature-Continuous Parabolic Speed Breakers: Vehicle Response and
   Design Implications", IJERT 15(03), 2026, doi:10.5281/zenodo.18910673 (parabola, sections
   3 and 6; C2 fillets, section 6).
.. [2] CROW (NL) design rules for sinusoidal ramps; BRRC (BE) sinusoidal round-top hump;
   IRC:99 (IN) circular hump.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field, fields
from functools import cached_property
from pathlib import Path
from typing import ClassVar

import numpy as np
from numpy.polynomial import Polynomial
from numpy.typing import ArrayLike

MAX_HEIGHT_M = 1.0
"""The highest hump a profile may have [m]: road humps and tables are 0.05-0.2 m high; far
beyond that a vehicle model with a point tyre contact means nothing (and 1e300 m overflows)."""
MAX_LENGTH_M = 1000.0
"""The longest hump a profile may have [m]: speed tables and cushions are at most tens of
metres long; a longer one is a mistake of units, and its crossing would not fit in memory."""
MAX_SURVEY_POINTS = 100_000
"""The most (x, z) points a measured profile may have: a survey of a 10 m hump every
millimetre has 10 000; a spline through millions would exhaust memory and time."""


@dataclass(frozen=True)
class Profile:
    """A hump of height ``height_m`` [m] and length ``length_m`` [m]; subclasses give the shape."""

    height_m: float
    length_m: float

    name: ClassVar[str]
    continuity: ClassVar[int]

    def __post_init__(self):
        for label, value, most in (
            ("height_m", self.height_m, MAX_HEIGHT_M),
            ("length_m", self.length_m, MAX_LENGTH_M),
        ):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{label} must be a positive number of metres, got {value!r}")
            if value > most:
                raise ValueError(f"{label} must be at most {most:g} m, got {value:g}")

    def derivatives(self, x_m: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """z [m], dz/dx [-], d2z/dx2 [1/m], d3z/dx3 [1/m^2] at positions ``x_m`` [m] (0 outside)."""
        x = np.asarray(x_m, dtype=float)
        inside = (x >= 0.0) & (x <= self.length_m)
        z, dz, d2z, d3z = (np.zeros_like(x) for _ in range(4))
        if np.any(inside):
            for array, values in zip((z, dz, d2z, d3z), self._inside(x[inside])):
                array[inside] = values
        return z, dz, d2z, d3z

    def z(self, x_m: ArrayLike) -> np.ndarray:
        """Elevation above the road [m] at ``x_m`` [m] (0 outside the hump)."""
        x = np.asarray(x_m, dtype=float)
        inside = (x >= 0.0) & (x <= self.length_m)
        if x.ndim == 1 and x.size and inside.all():  # as the ride solver asks: no copies
            return self._z_inside(x)
        out = np.zeros_like(x)
        if np.any(inside):
            out[inside] = self._z_inside(x[inside])
        return out

    @property
    def breakpoints_m(self) -> tuple[float, ...]:
        """Positions [m] where the formula of z or of one of its derivatives changes."""
        return (0.0, self.length_m)

    def options(self) -> dict:
        """The shape options beyond height and length, as given (for files and reports)."""
        return {
            f.name: getattr(self, f.name)
            for f in fields(self)
            if f.name not in ("height_m", "length_m")
        }

    def describe(self) -> str:
        """A short label for tables, e.g. ``parabolic 0.10x4.00 m``."""
        extra = "".join(f" {k}={v}" for k, v in self.options().items())
        return f"{self.name} {self.height_m:.2f}x{self.length_m:.2f} m{extra}"

    def _inside(self, x):
        raise NotImplementedError

    def _z_inside(self, x):
        """z alone on [0, L] (the solver samples only z); families with a cheaper z override it."""
        return self._inside(x)[0]


@dataclass(frozen=True)
class Parabolic(Profile):
    """The seed paper's parabola z = 4 h x (L - x) / L^2 (section 3 of [1]); slope 4h/L at the
    ends."""

    name: ClassVar[str] = "parabolic"
    continuity: ClassVar[int] = 0

    def _z_inside(self, x):
        return 4 * self.height_m * x * (self.length_m - x) / self.length_m**2

    def _inside(self, x):
        h, L = self.height_m, self.length_m
        return (
            self._z_inside(x),
            4 * h * (L - 2 * x) / L**2,
            np.full_like(x, -8 * h / L**2),
            np.zeros_like(x),
        )


@dataclass(frozen=True)
class Circular(Profile):
    """Circular arc through the ends and the crest (Watts / IRC:99 type), radius
    (L^2/4 + h^2) / 2h."""

    name: ClassVar[str] = "circular"
    continuity: ClassVar[int] = 0

    @property
    def radius_m(self) -> float:
        return (self.length_m**2 / 4 + self.height_m**2) / (2 * self.height_m)

    def _z_inside(self, x):
        R = self.radius_m
        return np.sqrt(R**2 - (x - self.length_m / 2) ** 2) - (R - self.height_m)

    def _inside(self, x):
        R, h = self.radius_m, self.height_m
        u = x - self.length_m / 2
        root = np.sqrt(R**2 - u**2)
        return (root - (R - h), -u / root, -(R**2) / root**3, -3 * R**2 * u / root**5)


@dataclass(frozen=True)
class Sinusoidal(Profile):
    """Full-period cosine hump z = h/2 (1 - cos(2 pi x / L)) (BRRC round-top); zero slope at
    the ends."""

    name: ClassVar[str] = "sinusoidal"
    continuity: ClassVar[int] = 1

    def _z_inside(self, x):
        # In place, the same operations in the same order: the ride solver asks for millions
        # of samples, and each temporary array of them cost half as much as the cosine.
        z = np.multiply(2 * np.pi / self.length_m, x)
        np.cos(z, out=z)
        np.subtract(1, z, out=z)
        return np.multiply(self.height_m / 2, z, out=z)

    def _inside(self, x):
        h, k = self.height_m, 2 * np.pi / self.length_m
        return (
            self._z_inside(x),
            h / 2 * k * np.sin(k * x),
            h / 2 * k**2 * np.cos(k * x),
            -h / 2 * k**3 * np.sin(k * x),
        )


@dataclass(frozen=True)
class C2Polynomial(Profile):
    """Curvature-continuous bump z = 64 h s^3 (1 - s)^3, s = x/L: z, z', z'' vanish at both ends."""

    name: ClassVar[str] = "c2-polynomial"
    continuity: ClassVar[int] = 2

    _SHAPE: ClassVar[Polynomial] = 64 * Polynomial([0, 1]) ** 3 * Polynomial([1, -1]) ** 3

    def _z_inside(self, x):
        s = x / self.length_m
        t = s * (1 - s)
        return 64 * self.height_m * (t * t * t)  # _SHAPE, in fewer array operations

    def _inside(self, x):
        h, L = self.height_m, self.length_m
        s = x / L
        return tuple(
            h / L**n * self._SHAPE.deriv(n)(s) if n else self._z_inside(x) for n in range(4)
        )


@dataclass(frozen=True)
class FlatTop(Profile):
    """Flat-top table: two ramps of (L - plateau)/2 around a plateau of ``plateau_m`` [m].

    ``ramp_shape`` "straight" (C0, slope jumps at four corners) or "sinusoidal"
    (half-cosine ramps z = h/2 (1 - cos(pi x / ramp)), C1; the CROW ramps).
    """

    plateau_m: float = 2.0
    ramp_shape: str = "straight"

    name: ClassVar[str] = "flat-top"
    RAMP_SHAPES: ClassVar[tuple[str, ...]] = ("straight", "sinusoidal")

    def __post_init__(self):
        super().__post_init__()
        if self.ramp_shape not in self.RAMP_SHAPES:
            raise ValueError(
                f"ramp_shape must be one of {', '.join(self.RAMP_SHAPES)}, got {self.ramp_shape!r}"
            )
        if not (math.isfinite(self.plateau_m) and 0 <= self.plateau_m < self.length_m):
            raise ValueError(
                f"plateau_m must be at least 0 and shorter than length_m "
                f"({self.length_m} m), got {self.plateau_m!r}"
            )

    @property
    def continuity(self) -> int:
        return 0 if self.ramp_shape == "straight" else 1

    @property
    def ramp_m(self) -> float:
        return (self.length_m - self.plateau_m) / 2

    @property
    def breakpoints_m(self):
        r = self.ramp_m
        return (0.0, r, self.length_m - r, self.length_m)

    def _ramp(self, u):
        """Up-ramp z and derivatives at distance ``u`` [m] from its foot."""
        h, r = self.height_m, self.ramp_m
        if self.ramp_shape == "straight":
            return h * u / r, np.full_like(u, h / r), np.zeros_like(u), np.zeros_like(u)
        k = np.pi / r
        return (
            h / 2 * (1 - np.cos(k * u)),
            h / 2 * k * np.sin(k * u),
            h / 2 * k**2 * np.cos(k * u),
            -h / 2 * k**3 * np.sin(k * u),
        )

    def _inside(self, x):
        r, L = self.ramp_m, self.length_m
        # Mirror the down-ramp onto the up-ramp: z even, z' and z''' odd about the crest.
        u = np.minimum(x, L - x)
        sign = np.where(x <= L / 2, 1.0, -1.0)
        z, dz, d2z, d3z = self._ramp(np.minimum(u, r))
        on_ramp = u < r
        return (
            z,
            np.where(on_ramp, sign * dz, 0.0),
            np.where(on_ramp, d2z, 0.0),
            np.where(on_ramp, sign * d3z, 0.0),
        )

    def _z_inside(self, x):
        u = np.minimum(np.minimum(x, self.length_m - x), self.ramp_m)  # on the plateau: r
        if self.ramp_shape == "straight":
            return self.height_m * u / self.ramp_m
        return self.height_m / 2 * (1 - np.cos(np.pi / self.ramp_m * u))


@dataclass(frozen=True)
class ParabolicFilleted(Profile):
    """The seed paper's remedy (section 6 of [1]): its parabola with C2 transition fillets.

    The central part is the parabola 4 h x (L - x) / L^2 of the same height and length; over
    ``fillet_m`` [m] at each end it is replaced by the quintic that leaves the road with zero
    slope and curvature and meets the parabola with equal height, slope and curvature.
    """

    fillet_m: float = 1.0

    name: ClassVar[str] = "parabolic-filleted"
    continuity: ClassVar[int] = 2

    def __post_init__(self):
        super().__post_init__()
        if not (math.isfinite(self.fillet_m) and 0 < self.fillet_m < self.length_m / 2):
            raise ValueError(
                f"fillet_m must be positive and under half of length_m "
                f"({self.length_m / 2} m), got {self.fillet_m!r}"
            )

    @property
    def breakpoints_m(self):
        return (0.0, self.fillet_m, self.length_m - self.fillet_m, self.length_m)

    def _fillet(self):
        """The fillet z(u) [m], u [m] from the hump's end: the quintic b3 s^3 + b4 s^4 + b5 s^5
        in s = u / fillet_m (zero height, slope and curvature at the road) that meets the
        parabola's height, slope and curvature at s = 1."""
        f = self.fillet_m
        at_join = np.array(Parabolic(self.height_m, self.length_m).derivatives(f)[:3], dtype=float)
        # The three conditions at s = 1, on z, f dz/du and f^2 d2z/du2
        conditions = np.array([[1.0, 1.0, 1.0], [3.0, 4.0, 5.0], [6.0, 12.0, 20.0]])
        b = np.linalg.solve(conditions, at_join * [1.0, f, f**2])
        return Polynomial([0.0, 0.0, 0.0, *b], domain=[0.0, f], window=[0.0, 1.0])

    def _inside(self, x):
        L, f = self.length_m, self.fillet_m
        fillet = self._fillet()
        u = np.minimum(x, L - x)
        sign = np.where(x <= L / 2, 1.0, -1.0)
        parabola = Parabolic(self.height_m, L).derivatives(x)
        in_fillet = u < f
        values = [fillet.deriv(n)(np.minimum(u, f)) for n in range(4)]
        odd = (1, 3)
        return tuple(
            np.where(in_fillet, sign * v if n in odd else v, p)
            for n, (v, p) in enumerate(zip(values, parabola))
        )

    def _z_inside(self, x):
        u = np.minimum(x, self.length_m - x)
        in_fillet = u < self.fillet_m
        z = Parabolic(self.height_m, self.length_m)._z_inside(x)
        z[in_fillet] = self._fillet()(u[in_fillet])
        return z


@dataclass(frozen=True)
class C2Spline(Profile):
    """Symmetric curvature-continuous hump whose shape is a few offsets (humpsim's design family).

    ``shape`` is n comma-separated numbers y_1..y_n [-]: z/h at the equally spaced points
    u_i = i/(n + 1) of the rising half, u = 2x/L from the foot (u = 0) to the crest (u = 1).
    The rising half is the quintic interpolating spline through (0, 0), (u_i, y_i) and (1, 1)
    with z' = z'' = 0 at the foot and z' = z''' = 0 at the crest; the falling half is its
    mirror image. So z, z' and z'' vanish at both ends (C2 with the road, the seed paper's
    recommendation, section 6 of [1]) and the profile is C4 inside, crest included. The
    offsets must rise without falling back (z' >= 0 on the rising half), so the crest height
    is h. ``shape=""`` is the single quintic (20 u^3 - 25 u^4 + 8 u^5) / 3. The default is
    the shape :func:`humpsim.design.optimise_shape` finds with its defaults (passenger car and
    bus, seed 0) for 0.10 m x 4 m at 30 km/h (docs/design-tables.md); a shape is
    dimensionless, any h and L scale it.
    """

    shape: str = "0.1091,0.3823,0.6805,0.925"

    name: ClassVar[str] = "c2-spline"
    continuity: ClassVar[int] = 2

    def __post_init__(self):
        super().__post_init__()
        if isinstance(self.shape, str):
            parts = [p.strip() for p in self.shape.split(",")] if self.shape.strip() else []
        else:
            parts = list(self.shape)
        try:
            values = [float(p) for p in parts]
        except (TypeError, ValueError):
            raise ValueError(
                f"shape must be comma-separated numbers (z/h at equally spaced "
                f"points of the rising half), got {self.shape!r}"
            ) from None
        if not all(math.isfinite(v) and 0 < v < 1 for v in values):
            raise ValueError(
                f"shape values are z/h inside the rising half and must lie "
                f"strictly between 0 and 1, got {self.shape!r}"
            )
        # One spelling per shape, so equal shapes give equal profiles and design keys.
        object.__setattr__(self, "shape", ",".join(repr(v) for v in values))
        if self.lowest_slope(values) < -1e-9:  # rounding of a slope that touches zero
            raise ValueError(
                f"shape {self.shape!r} falls back on its way to the crest or "
                "dips below the road: give offsets that rise smoothly"
            )

    @property
    def shape_values(self) -> tuple[float, ...]:
        """The offsets y_i = z/h [-] of ``shape`` as numbers."""
        return tuple(float(v) for v in self.shape.split(",")) if self.shape else ()

    @property
    def breakpoints_m(self):
        n = len(self.shape_values)
        half = [i / (n + 1) * self.length_m / 2 for i in range(n + 2)]
        return tuple(sorted(set(half) | {self.length_m - x for x in half}))

    @staticmethod
    def rising_half(values):
        """The rising half z/h [-] over u = 2x/L [-] through the offsets ``values`` (y_i) as a
        quintic B-spline, unchecked (an optimiser may try shapes that fall back)."""
        # here, not at the top: only spline shapes need scipy.interpolate (0.2 s to load)
        from scipy.interpolate import make_interp_spline

        y = np.asarray(values, dtype=float)
        u = np.linspace(0.0, 1.0, y.size + 2)
        return make_interp_spline(
            u,
            np.concatenate([[0.0], y, [1.0]]),
            k=5,
            bc_type=([(1, 0.0), (2, 0.0)], [(1, 0.0), (3, 0.0)]),
        )

    @classmethod
    def lowest_slope(cls, values) -> float:
        """Smallest d(z/h)/du [-] of the rising half through ``values``, on 401 points from
        foot to crest: negative if the shape falls back or dips below the road."""
        return float(np.min(cls.rising_half(values)(np.linspace(0.0, 1.0, 401), nu=1)))

    @cached_property
    def _half(self):
        return self.rising_half(self.shape_values)

    def _inside(self, x):
        h, L = self.height_m, self.length_m
        u = np.clip(2 * np.minimum(x, L - x) / L, 0.0, 1.0)
        sign = np.where(x <= L / 2, 1.0, -1.0)
        # d^n z/dx^n = h (2/L)^n p^(n)(u); odd orders change sign on the falling half
        return tuple(
            h * (2 / L) ** n * self._half(u, nu=n) * (sign if n % 2 else 1.0) for n in range(4)
        )


@dataclass(frozen=True)
class Measured(Profile):
    """A hump as built, from surveyed (x, z) offsets: a quintic spline through them.

    Read with :func:`read_points_csv` (columns ``x_m``, ``z_m``); height and length come from
    the points. ``smoothing`` [m] is the survey's r.m.s. error the spline may leave at the
    points (None or 0: through every point). A quintic has a continuous third derivative
    and imposes no end conditions, so the continuity with the road is judged from the
    spline's end slope and curvature as the data have them.
    """

    points_csv: str = ""
    smoothing: float | None = None
    x_m: tuple = field(default=(), repr=False)
    z_m: tuple = field(default=(), repr=False)

    name: ClassVar[str] = "measured"

    def __post_init__(self):
        super().__post_init__()
        if len(self.x_m) < 5:
            raise ValueError("a measured profile needs at least 5 (x, z) points")

    @classmethod
    def from_points(
        cls,
        x_m: ArrayLike,
        z_m: ArrayLike,
        smoothing: float | None = None,
        points_csv: str | Path = "",
    ) -> Measured:
        """Build from offsets ``x_m`` [m] (increasing) and ``z_m`` [m]; x is shifted to start
        at 0."""
        x = np.asarray(x_m, dtype=float)
        z = np.asarray(z_m, dtype=float)
        if x.ndim != 1 or x.shape != z.shape or x.size < 5:
            raise ValueError("a measured profile needs at least 5 (x, z) points of equal count")
        if not np.all(np.isfinite(x)) or not np.all(np.isfinite(z)):
            raise ValueError("measured profile points must be finite numbers")
        if np.any(np.diff(x) <= 0):
            raise ValueError("measured profile x_m must increase strictly")
        height = float(z.max())
        if height <= 0:
            raise ValueError("measured profile has no point above the road (max z_m <= 0)")
        if max(abs(z[0]), abs(z[-1])) > 0.05 * height:
            raise ValueError(
                "a measured profile must start and end at road level "
                f"(first z_m={z[0]}, last z_m={z[-1]})"
            )
        x = x - x[0]
        return cls(
            height,
            float(x[-1]),
            points_csv=str(points_csv),
            smoothing=smoothing,
            x_m=tuple(x),
            z_m=tuple(z),
        )

    def options(self) -> dict:
        return {"points_csv": self.points_csv, "smoothing": self.smoothing}

    @property
    def continuity(self) -> int:
        _, dz, d2z, _ = (np.asarray(v) for v in self._spline_values(np.array([0.0, self.length_m])))
        slope_scale = self.height_m / self.length_m
        if np.max(np.abs(dz)) > 0.02 * slope_scale:
            return 0
        return 2 if np.max(np.abs(d2z)) < 0.02 * slope_scale / self.length_m else 1

    @property
    def breakpoints_m(self):
        return tuple(float(v) for v in self.x_m)

    @cached_property
    def _spline(self):
        # here, not at the top: only measured profiles need scipy.interpolate (0.2 s to load)
        from scipy.interpolate import make_splrep

        residual = len(self.x_m) * (self.smoothing or 0.0) ** 2  # allowed sum of squares [m^2]
        return make_splrep(np.asarray(self.x_m), np.asarray(self.z_m), k=5, s=residual)

    def _spline_values(self, x):
        return tuple(self._spline(x, nu=n) for n in range(4))

    def _inside(self, x):
        return self._spline_values(x)


def read_points_csv(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read surveyed offsets from a CSV with columns ``x_m`` and ``z_m`` (metres).

    Raises ValueError naming the file, column and value on bad input.
    """
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8") as handle:
            reader = csv.DictReader(handle)
            rows = []
            for row in reader:
                if len(rows) == MAX_SURVEY_POINTS:
                    raise ValueError(
                        f"{path}: more than {MAX_SURVEY_POINTS} points (a "
                        "survey of a hump has tens to thousands)"
                    )
                rows.append((reader.line_num, row))  # file lines, blank ones counted
    except OSError as error:
        raise ValueError(f"{path}: cannot read ({error.strerror})") from None
    except (UnicodeDecodeError, csv.Error) as error:
        raise ValueError(f"{path}: not a UTF-8 CSV file ({error})") from None
    if not rows or not {"x_m", "z_m"} <= set(rows[0][1]):
        raise ValueError(f"{path}: needs columns x_m and z_m")
    columns = {}
    for name in ("x_m", "z_m"):
        values = []
        for line, row in rows:
            try:
                values.append(float(row[name]))
            except (TypeError, ValueError):
                raise ValueError(
                    f"{path}: line {line}, column {name}: not a number: {row[name]!r}"
                ) from None
        columns[name] = np.array(values)
    return columns["x_m"], columns["z_m"]


PROFILES: dict[str, type[Profile]] = {
    cls.name: cls
    for cls in (
        Parabolic,
        Circular,
        Sinusoidal,
        FlatTop,
        C2Polynomial,
        ParabolicFilleted,
        C2Spline,
        Measured,
    )
}


def profile_options(name: str) -> dict[str, object]:
    """The shape options of profile ``name`` beyond height and length, with their defaults."""
    return {
        f.name: f.default
        for f in fields(PROFILES[name])
        if f.name not in ("height_m", "length_m", "x_m", "z_m")
    }


def make_profile(
    name: str, height_m: float | None = None, length_m: float | None = None, **options: object
) -> Profile:
    """Build the profile ``name`` from height [m], length [m] and its shape options.

    The one constructor the CLI, hump files and studies use. A measured profile takes its
    height and length from ``points_csv``. Raises ValueError with a one-line reason.
    """
    if name not in PROFILES:
        raise ValueError(f"unknown profile {name!r}; known: {', '.join(PROFILES)}")
    allowed = profile_options(name)
    unknown = set(options) - set(allowed)
    if unknown:
        raise ValueError(
            f"profile {name!r} has no option {sorted(unknown)[0]!r}; "
            f"options: {', '.join(allowed) or 'none'}"
        )
    if name == Measured.name:
        if not options.get("points_csv"):
            raise ValueError("profile 'measured' needs points_csv (a CSV with x_m, z_m)")
        x, z = read_points_csv(options["points_csv"])
        try:
            return Measured.from_points(
                x, z, smoothing=options.get("smoothing"), points_csv=options["points_csv"]
            )
        except ValueError as error:
            raise ValueError(f"{options['points_csv']}: {error}") from None
    if height_m is None or length_m is None:
        raise ValueError(f"profile {name!r} needs height_m and length_m")
    return PROFILES[name](float(height_m), float(length_m), **options)
