"""Free-vibration records of a leg's damper (`tdrslip damper identify`): CSV, time (s) and angle (rad)."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from tdrslip_core.damper import DamperError

FloatArray = NDArray[np.float64]


def read_decay_csv(path: str | os.PathLike[str]) -> tuple[FloatArray, FloatArray]:
    """Read a free-vibration record: CSV with a header row, columns time (s) and angle (rad).

    Blank lines are skipped. A first row that parses as two numbers is taken as data (no
    header). Errors are one-line DamperErrors that name the file and, where it applies, the line.
    """
    p = Path(path)
    try:
        with p.open(newline='', encoding='utf-8-sig') as fh:
            rows = [(i, row) for i, row in enumerate(csv.reader(fh), start=1)
                    if row and any(cell.strip() for cell in row)]
    except FileNotFoundError:
        msg = f'{p}: no such file'
        raise DamperError(msg) from None
    except IsADirectoryError:
        msg = f'{p}: is a directory, not a CSV file'
        raise DamperError(msg) from None
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        msg = f'{p}: cannot read CSV ({str(exc).splitlines()[0]})'
        raise DamperError(msg) from None
    if not rows:
        msg = f'{p}: empty file (expected a header row and columns time_s, angle_rad)'
        raise DamperError(msg)

    def _numbers(row: list[str]) -> tuple[float, float] | None:
        try:
            return float(row[0]), float(row[1])
        except ValueError:
            return None

    first_line, first = rows[0]
    if len(first) != 2:
        msg = f'{p}: line {first_line}: expected 2 columns (time_s, angle_rad), got {len(first)}'
        raise DamperError(msg)
    data_rows = rows if _numbers(first) is not None else rows[1:]
    if not data_rows:
        msg = f'{p}: no data rows after the header'
        raise DamperError(msg)
    t = np.empty(len(data_rows))
    angle = np.empty(len(data_rows))
    for j, (line, row) in enumerate(data_rows):
        if len(row) != 2:
            msg = f'{p}: line {line}: expected 2 columns (time_s, angle_rad), got {len(row)}'
            raise DamperError(msg)
        values = _numbers(row)
        if values is None:
            msg = f'{p}: line {line}: non-numeric value in {",".join(row)!r}'
            raise DamperError(msg)
        t[j], angle[j] = values
    return t, angle
