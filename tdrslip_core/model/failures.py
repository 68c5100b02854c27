"""Why a stride fails: the one list of status codes (the compiled kernel writes them as ints)."""

from __future__ import annotations

from enum import IntEnum


class Failure(IntEnum):
    """A stride's outcome: OK, or the first condition that ended it (eq. numbers from the paper)."""

    OK = 0
    NEGATIVE_FORCE_AT_TOUCHDOWN = 1
    RIM_THROUGH_GROUND = 2
    MASS_THROUGH_GROUND = 3
    STANCE_TOO_LONG = 4
    BACKWARD_LIFTOFF = 5
    APEX_BELOW_TOUCHDOWN = 6
    SINGULAR_LEG = 7
    NON_FINITE = 8
    BAD_TOUCHDOWN = 9

    @property
    def reason(self) -> str:
        """The name results and reports carry ('ok', 'rim_through_ground', ...)."""
        return self.name.lower()

    @property
    def description(self) -> str:
        return _DESCRIPTIONS[self]


_DESCRIPTIONS: dict[Failure, str] = {
    Failure.OK: 'stride completed',
    Failure.NEGATIVE_FORCE_AT_TOUCHDOWN: 'vertical ground force negative at touchdown',
    Failure.RIM_THROUGH_GROUND: 'rim end or joint reaches the ground (cos(phi - theta) <= 0)',
    Failure.MASS_THROUGH_GROUND: 'mass reaches the ground in stance',
    Failure.STANCE_TOO_LONG: 'stance longer than the bound t_max',
    Failure.BACKWARD_LIFTOFF: 'liftoff with xdot <= 0, eq. (11)',
    Failure.APEX_BELOW_TOUCHDOWN: 'flight never reaches the touchdown height descending, eq. (12)',
    Failure.SINGULAR_LEG: 'leg nearly straight: |sin phi + cos theta| < 0.02 (Jacobian singular)',
    Failure.NON_FINITE: 'integration produced non-finite values',
    Failure.BAD_TOUCHDOWN: 'touchdown state not finite, negative speed or impossible leg pose',
}
