"""Where the package's data lives: share/tdrslip_hexapod (package.xml, config/, launch/, meshes/).

Looked up in the ament index (AMENT_PREFIX_PATH), as `ros2 run` and launch files do. An editable
install (`make .venv/.installed`, `pip install -e .`) does not install data files and registers
nothing in the index; its data is the source tree next to the packages.
"""

from __future__ import annotations

from pathlib import Path

from ament_index_python.packages import PackageNotFoundError, get_package_share_directory

from tdrslip_ros.graph import PACKAGE

_SOURCE_TREE = Path(__file__).resolve().parents[2]


def share_dir() -> Path:
    """share/tdrslip_hexapod of the ament prefix that has the package, else the source tree."""
    try:
        return Path(get_package_share_directory(PACKAGE))
    except (PackageNotFoundError, OSError):  # OSError: AMENT_PREFIX_PATH is not set
        return _SOURCE_TREE


def config_dir() -> Path:
    """The package's config/ (robot.yaml, sim.yaml, experiments/, ...)."""
    return share_dir() / 'config'
