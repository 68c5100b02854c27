"""Running an atlas sweep: worker processes or a Dask cluster, resumable, with a journal.

Finished cells are appended, one JSON line each and fsync'ed, to ``<out>.partial.jsonl``
as they arrive; an interrupted sweep (Ctrl-C, kill, power loss) keeps them, and the same
command continues from them. When every cell is done the atlas is written atomically to
``<out>`` and the journal removed. A torn last journal line (killed mid-write) is ignored.

Scheduling: ``workers`` local processes (spawned, one numba thread each) by default, or the
Dask distributed scheduler at ``scheduler`` ('tcp://host:port'); the result is the same
either way, to the last bit, because every cell is a deterministic pure function.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Any

from tdrslip_core.maps.atlas import Atlas, AtlasError, AtlasPoint, AtlasSpec, Cell, assemble, compute_cell

ProgressCallback = Callable[[int, int], None]


def journal_path(out: Path) -> Path:
    return out.with_name(out.name + '.partial.jsonl')


def _read_journal(path: Path, spec: AtlasSpec) -> dict[str, list[AtlasPoint]]:
    done: dict[str, list[AtlasPoint]] = {}
    if not path.exists():
        return done
    lines = path.read_text().splitlines()
    if not lines:
        return done
    try:
        header = json.loads(lines[0])
    except json.JSONDecodeError:
        msg = f'{path}: journal header is not JSON; delete the file to start over'
        raise AtlasError(msg) from None
    if AtlasSpec.from_json(header.get('spec', {})) != spec:
        msg = (f'{path}: journal of a different sweep (other options); rerun with the same options, '
               f'or delete it to start over')
        raise AtlasError(msg)
    for line in lines[1:]:
        try:
            rec = json.loads(line)
            done[str(rec['cell'])] = [AtlasPoint.from_json(p) for p in rec['points']]
        except (json.JSONDecodeError, KeyError, AtlasError):
            continue  # a torn line from a kill mid-write: recompute that cell
    return done


class _Journal:
    def __init__(self, path: Path, spec: AtlasSpec) -> None:
        self.path = path
        new = not path.exists() or path.stat().st_size == 0
        path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = path.open('a')
        if new:
            self._write({'format': 'tdrslip-atlas-journal', 'spec': spec.to_json()})
        elif not path.read_text().endswith('\n'):
            self._fh.write('\n')  # end a torn line so the next record starts clean

    def _write(self, obj: Any) -> None:
        self._fh.write(json.dumps(obj, separators=(',', ':')) + '\n')
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def add(self, cell: Cell, points: list[AtlasPoint]) -> None:
        self._write({'cell': cell.key, 'points': [p.to_json() for p in points]})

    def close(self) -> None:
        self._fh.close()


def _worker_init() -> None:
    import numba

    numba.set_num_threads(1)


def _local_results(spec: AtlasSpec, cells: list[Cell], workers: int
                   ) -> Iterator[tuple[Cell, list[AtlasPoint]]]:
    if workers <= 1:
        for cell in cells:
            yield cell, compute_cell(spec, cell)
        return
    import multiprocessing

    ctx = multiprocessing.get_context('spawn')
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init) as pool:
        pending: dict[Future[list[AtlasPoint]], Cell] = {
            pool.submit(compute_cell, spec, cell): cell for cell in cells}
        try:
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    cell = pending.pop(fut)
                    yield cell, fut.result()
        finally:
            for fut in pending:
                fut.cancel()


def _dask_results(spec: AtlasSpec, cells: list[Cell], scheduler: str
                  ) -> Iterator[tuple[Cell, list[AtlasPoint]]]:
    from distributed import Client, as_completed

    client = Client(scheduler, timeout='20s')
    try:
        futures = {client.submit(compute_cell, spec, cell, pure=False): cell for cell in cells}
        for fut in as_completed(list(futures)):
            yield futures[fut], fut.result()
    finally:
        client.close()


def run_sweep(spec: AtlasSpec, out: Path, *, workers: int | None = None, scheduler: str | None = None,
              progress: ProgressCallback | None = None) -> Atlas:
    """Compute (or finish) the atlas of ``spec`` and write it to ``out``; returns it."""
    out = Path(out)
    jpath = journal_path(out)
    if out.exists() and not jpath.exists():
        existing = Atlas.load(out)
        if existing.spec == spec:
            if progress is not None:
                progress(len(spec.cells()), len(spec.cells()))
            return existing
        msg = f'{out}: exists and holds another sweep; choose another --out or delete it'
        raise AtlasError(msg)
    done = _read_journal(jpath, spec)
    cells = spec.cells()
    todo = [c for c in cells if c.key not in done]
    n_workers = workers if workers is not None else max(1, min(len(todo), os.cpu_count() or 1))
    if n_workers < 1:
        msg = f'workers = {workers!r} must be >= 1'
        raise AtlasError(msg)
    total = len(cells)
    if progress is not None:
        progress(total - len(todo), total)
    journal = _Journal(jpath, spec)
    try:
        stream = (_dask_results(spec, todo, scheduler) if scheduler
                  else _local_results(spec, todo, n_workers))
        for cell, points in stream:
            done[cell.key] = points
            journal.add(cell, points)
            if progress is not None:
                progress(len(done), total)
    finally:
        journal.close()
    # No wall times in the file: the same spec gives the same bytes (the CLI prints the time taken).
    meta = {'cells': total, 'scheduler': scheduler or f'local x{n_workers}'}
    atlas = assemble(spec, done, meta)
    out.parent.mkdir(parents=True, exist_ok=True)
    atlas.save(out)
    jpath.unlink()
    return atlas
