"""Model and robot parameters as small frozen dataclasses, with the paper's groups.

The dimensionless model has l0 = 1 (hip height standing with the upper segment vertical,
l0 = l + r (1 - cos phi0)), m = 1 and g = 1. The dimensionless groups (Section II):

    tau~ = tau / (m g l0),  k~ = k_t / (m g l0),  c~ = c_t / (m l0 sqrt(g l0)),
    v~ = v / sqrt(g l0),    t~ = t sqrt(g / l0),  alpha, beta unchanged.

Torque sign: ``tau`` is positive when it does positive work on forward running. Forward
running has theta decreasing in stance, so the generalized force of eq. (6) is
Q_theta = -tau (see ``ModelParams.q_theta``).

Torque profile (the paper's future work, Conclusion: "modifying the input torque profile"):
with ``tau_rise`` > 0 the hip torque rises from 0 at touchdown to ``tau`` over ``tau_rise``
after touchdown as a C1 smoothstep and stays at ``tau`` (``dynamics.torque_ramp``);
``tau_rise`` = 0 is the paper's constant torque, built instantly at touchdown. ``RobotParams.tau_rise_s``
is the same in seconds; ``to_model`` / ``from_model`` are the one place it is converted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from tdrslip_core.damper import DAMPER_PRESETS, TABLE_II_K_T
from tdrslip_core.model import dynamics as _dyn

G_EARTH = 9.80665  # m/s^2, the model's g (standard gravity): atlas, plans
#: m/s^2, the simulated world's gravity (config/sim.yaml `gravity`, test_params_files checks it):
#: what the robot's legs weigh there. It differs from G_EARTH by 0.03 % (docs/decisions.md, Issue 14).
SIM_GRAVITY = 9.81

# Table I (the built robot's legs) and its mass, which the paper does not give: RobotParams'
# defaults; config/robot.yaml holds the same values (test_params_files checks them).
ROBOT_MASS_KG = 2.9
TABLE_I_L0_M = 0.146  # leg length: hip height standing on the rim, eq. (2) at theta = 90 deg
TABLE_I_RIM_RADIUS_M = 0.070
TABLE_I_PHI0_DEG = 60.0  # damper position: the spring's rest angle


class ParameterError(ValueError):
    """A model input (parameter, state, grid) is outside its domain; the message names it."""

#: Longest relaxation time c_t / k_t of a leg's spring-damper, in units of sqrt(l0 / g) (about one
#: stance at the paper's speeds). The model's passive joint is massless, so its angle relaxes with
#: exactly c / k (eq. (6) with no joint inertia): a slower damper keeps the spring from compressing
#: within a stance, the leg acts rigid and there is no running for the template to find (a search
#: for it only takes minutes to find nothing). In the model this is c~ <= k~ * MAX_DAMPER_RELAXATION.
MAX_DAMPER_RELAXATION = 1.0


def _check(name: str, value: float, *, low: float = 0.0, high: float = math.inf,
           low_open: bool = False, high_open: bool = True) -> float:
    """Return ``value`` as float, or raise ValueError naming ``name`` and the allowed range."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        msg = f'{name} must be a number, got {value!r}'
        raise ParameterError(msg) from None
    lo_ok = x > low if low_open else x >= low
    hi_ok = x < high if high_open else x <= high
    if not math.isfinite(x) or not lo_ok or not hi_ok:
        lo_b = '(' if low_open else '['
        hi_b = ')' if high_open else ']'
        msg = f'{name} = {value!r} is outside the allowed range {lo_b}{low:g}, {high:g}{hi_b}'
        raise ParameterError(msg)
    return x


@dataclass(frozen=True)
class ModelParams:
    """Dimensionless TDR-SLIP parameters (l0 = m = g = 1).

    l: upper segment length; r: rim radius; phi0: spring rest angle (rad);
    k, c, tau: torsional stiffness, damping and hip torque (tau > 0 does positive work);
    tau_rise: time over which the torque rises from 0 to tau after touchdown (0: a step).
    R-SLIP is c = tau = 0.
    """

    l: float = 111.0 / 146.0
    r: float = 70.0 / 146.0
    phi0: float = math.radians(60.0)
    k: float = 5.0
    c: float = 1.0
    tau: float = 0.3
    tau_rise: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, 'l', _check('l', self.l, low=0.0, low_open=True))
        object.__setattr__(self, 'r', _check('r', self.r, low=0.0, low_open=True))
        object.__setattr__(self, 'phi0', _check('phi0', self.phi0, low=0.0, high=math.pi,
                                                low_open=True, high_open=True))
        object.__setattr__(self, 'k', _check('k', self.k, low=0.0, low_open=True))
        object.__setattr__(self, 'c', _check('c', self.c))
        object.__setattr__(self, 'tau', _check('tau', self.tau))
        object.__setattr__(self, 'tau_rise', _check('tau_rise', self.tau_rise))

    @property
    def q_theta(self) -> float:
        """Generalized force on theta, eq. (6), in the paper's coordinates: Q_theta = -tau
        (at full torque, i.e. from ``tau_rise`` after touchdown on)."""
        return -self.tau

    def q_theta_at(self, t: float) -> float:
        """Q_theta at time ``t`` after touchdown: -tau(t), eq. (6) with the torque profile."""
        return _dyn.q_theta_at(t, -self.tau, self.tau_rise)

    @property
    def is_conservative(self) -> bool:
        """R-SLIP: no damping and no torque (the energy eigenvalue is exactly 1)."""
        return self.c == 0.0 and self.tau == 0.0

    @property
    def l0(self) -> float:
        """Standing hip height l + r (1 - cos phi0), in units of the reference length."""
        return self.l + self.r * (1.0 - math.cos(self.phi0))

    def replace(self, **changes: float) -> ModelParams:
        values = {'l': self.l, 'r': self.r, 'phi0': self.phi0, 'k': self.k, 'c': self.c,
                  'tau': self.tau, 'tau_rise': self.tau_rise}
        values.update(changes)
        return ModelParams(**values)

    @classmethod
    def from_geometry(cls, *, r_over_l0: float, phi0: float, k: float, c: float,
                      tau: float, tau_rise: float = 0.0) -> ModelParams:
        """Model with l0 = 1 exactly: l = 1 - r (1 - cos phi0)."""
        r = _check('r_over_l0', r_over_l0, low=0.0, low_open=True)
        p0 = _check('phi0', phi0, low=0.0, high=math.pi, low_open=True)
        l = 1.0 - r * (1.0 - math.cos(p0))
        if l <= 0.0:
            msg = (f'r_over_l0 = {r_over_l0!r} with phi0 = {math.degrees(p0):g} deg leaves no upper '
                   f'segment (l = {l:g}); need r (1 - cos phi0) < 1')
            raise ParameterError(msg)
        return cls(l=l, r=r, phi0=p0, k=k, c=c, tau=tau, tau_rise=tau_rise)


@dataclass(frozen=True)
class RobotParams:
    """Dimensional robot (SI units). Spring, damper and torque are PER LEG; a tripod of
    ``legs_in_stance`` legs is the model's single leg, so the model's k, c, tau are that many
    legs' worth. ``tau_rise_s``: the torque's rise time after touchdown (s).
    """

    mass: float = ROBOT_MASS_KG
    l0: float = TABLE_I_L0_M
    r: float = TABLE_I_RIM_RADIUS_M
    phi0: float = math.radians(TABLE_I_PHI0_DEG)
    k_t: float = TABLE_II_K_T
    c_t: float = DAMPER_PRESETS['1M']
    tau: float = 0.0
    legs_in_stance: int = 3
    g: float = field(default=G_EARTH)
    tau_rise_s: float = 0.0

    def __post_init__(self) -> None:
        for name in ('mass', 'l0', 'r', 'k_t', 'g'):
            object.__setattr__(self, name, _check(name, getattr(self, name), low=0.0, low_open=True))
        object.__setattr__(self, 'phi0', _check('phi0', self.phi0, low=0.0, high=math.pi,
                                                low_open=True))
        object.__setattr__(self, 'c_t', _check('c_t', self.c_t))
        object.__setattr__(self, 'tau', _check('tau', self.tau))
        object.__setattr__(self, 'tau_rise_s', _check('tau_rise_s', self.tau_rise_s))
        if isinstance(self.legs_in_stance, bool) or not isinstance(self.legs_in_stance, int) \
                or self.legs_in_stance < 1:
            msg = f'legs_in_stance = {self.legs_in_stance!r} must be an integer >= 1'
            raise ParameterError(msg)
        if self.r * (1.0 - math.cos(self.phi0)) >= self.l0:
            msg = (f'r = {self.r!r} m with phi0 = {math.degrees(self.phi0):g} deg is geometrically '
                   f'impossible for l0 = {self.l0!r} m: need r (1 - cos phi0) < l0')
            raise ParameterError(msg)

    @property
    def l(self) -> float:
        """Upper segment length (m): l0 = l + r (1 - cos phi0)."""
        return self.l0 - self.r * (1.0 - math.cos(self.phi0))

    @property
    def weight(self) -> float:
        return self.mass * self.g

    @property
    def time_scale(self) -> float:
        """Seconds per dimensionless time unit, sqrt(l0 / g)."""
        return math.sqrt(self.l0 / self.g)

    @property
    def speed_scale(self) -> float:
        """m/s per dimensionless speed unit, sqrt(g l0)."""
        return math.sqrt(self.g * self.l0)

    @property
    def max_c_t(self) -> float:
        """Largest meaningful per-leg c_t (N m s/rad): k_t * MAX_DAMPER_RELAXATION * sqrt(l0 / g)."""
        return self.k_t * MAX_DAMPER_RELAXATION * self.time_scale

    @property
    def force_scale(self) -> float:
        """N per dimensionless force unit, m g."""
        return self.mass * self.g

    def to_model(self) -> ModelParams:
        """The paper's dimensionless groups for one tripod of legs in stance."""
        n = self.legs_in_stance
        mgl = self.mass * self.g * self.l0
        return ModelParams(
            l=self.l / self.l0,
            r=self.r / self.l0,
            phi0=self.phi0,
            k=n * self.k_t / mgl,
            c=n * self.c_t / (self.mass * self.l0 * math.sqrt(self.g * self.l0)),
            tau=n * self.tau / mgl,
            tau_rise=self.tau_rise_s / self.time_scale,
        )

    @classmethod
    def from_model(cls, model: ModelParams, *, mass: float, l0: float, legs_in_stance: int = 3,
                   g: float = G_EARTH) -> RobotParams:
        """Inverse of ``to_model``: per-leg k_t, c_t, tau for a robot of ``mass`` and ``l0``.

        The model's own length unit is rescaled so that its l0 maps to ``l0``.
        """
        mass = _check('mass', mass, low=0.0, low_open=True)
        l0 = _check('l0', l0, low=0.0, low_open=True)
        scale = l0 / model.l0  # metres per model length unit
        seconds = math.sqrt(scale / g)  # seconds per model time unit
        n = legs_in_stance
        mgl = mass * g * l0
        return cls(
            mass=mass, l0=l0, r=model.r * scale, phi0=model.phi0,
            k_t=model.k * mgl / n / model.l0,
            c_t=model.c * mass * l0 * math.sqrt(g * l0) / n / model.l0 ** 1.5,
            tau=model.tau * mgl / n / model.l0,
            legs_in_stance=n, g=g, tau_rise_s=model.tau_rise * seconds,
        )
