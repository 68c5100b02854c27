"""The shell commands of README.md's ```sh blocks, for the tests that check or run them."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SHARE = 'install/tdrslip_hexapod/share/tdrslip_hexapod'  # $share in the README's workspace lines


def commands(readme: Path = REPO / 'README.md') -> list[str]:
    """Every command line of the ```sh blocks as written (continuations joined, comments dropped)."""
    out: list[str] = []
    for block in re.findall(r'```sh\n(.*?)```', readme.read_text(), flags=re.S):
        text = block.replace('\\\n', ' ')
        for line in text.splitlines():
            if shlex.split(line, comments=True):
                out.append(re.sub(r'\s+#[^\'"]*$', '', line).strip())
    return out


def words(command: str, variables: dict[str, str]) -> list[str]:
    """The words of a command with $name / ${name} expanded from `variables` (others kept)."""
    def expand(word: str) -> str:
        return re.sub(r'\$\{?(\w+)\}?', lambda m: variables.get(m.group(1), m.group(0)), word)
    return [expand(w) for w in shlex.split(command)]


def source_path(path: str) -> Path:
    """A file named in a README command, as a path of this source tree (the workspace's
    src/tdrslip_hexapod/ and the installed share/ hold the same files: test_package_contract)."""
    for prefix in (SHARE + '/', 'src/tdrslip_hexapod/'):
        if path.startswith(prefix):
            return REPO / path[len(prefix):]
    return REPO / path
