"""TDR-SLIP model and its analysis: numbers in, numbers out (numpy, scipy, numba only).

No ROS, no pybullet, no files, no plotting (test/core/test_purity.py checks it). The rooms:

- model/: parameters (Table I), the stance/flight dynamics, the compiled kernel, one stride;
- maps/: the touchdown return map, its fixed points, the atlas of them;
- planning/: the planner, the tripod gait schedule, stride-to-stride control, anchor corrections;
- experiments/: strides from force-plate data, the findings the atlas supports;
- damper.py: the rotary silicone-oil damper (Table II).

The names below are the public API; they load on first use, so importing one submodule does
not compile the kernel of another.
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = '0.1.0'

_EXPORTS: dict[str, str] = {
    'ModelParams': 'tdrslip_core.model.params',
    'RobotParams': 'tdrslip_core.model.params',
    'StrideResult': 'tdrslip_core.model.stride',
    'simulate_stride': 'tdrslip_core.model.stride',
    'FixedPoint': 'tdrslip_core.maps.return_map',
    'SearchGrid': 'tdrslip_core.maps.return_map',
    'evaluate_map': 'tdrslip_core.maps.return_map',
    'find_fixed_points': 'tdrslip_core.maps.return_map',
    'newton_refine': 'tdrslip_core.maps.return_map',
    'Atlas': 'tdrslip_core.maps.atlas',
    'AtlasError': 'tdrslip_core.maps.atlas',
    'AtlasPoint': 'tdrslip_core.maps.atlas',
    'AtlasSpec': 'tdrslip_core.maps.atlas',
    'Plan': 'tdrslip_core.planning.planner',
    'RobotLimits': 'tdrslip_core.planning.planner',
    'plan_running': 'tdrslip_core.planning.planner',
    'GaitError': 'tdrslip_core.planning.gait',
    'ModelPlan': 'tdrslip_core.planning.gait',
    'TripodGait': 'tdrslip_core.planning.gait',
    'plan_from_fixed_point': 'tdrslip_core.planning.gait',
    'StrideController': 'tdrslip_core.planning.control',
    'DamperError': 'tdrslip_core.damper',
    'resolve_damper': 'tdrslip_core.damper',
}

__all__ = ['__version__', *_EXPORTS]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        msg = f'module {__name__!r} has no attribute {name!r}'
        raise AttributeError(msg)
    return getattr(importlib.import_module(module), name)


def __dir__() -> list[str]:
    return sorted(__all__)
