"""Are two runs' outputs the same? Atlas files byte for byte; bags message for message.

    python benchmarks/bag_identity.py A B

A and B: two atlas files, two bag directories, or two directories holding bags at the same relative
paths (experiment or campaign outputs: <out>/run_k/bag). Exit 0 when every pair is IDENTICAL or
EQUIVALENT, 1 when some pair DIFFERs.

Atlas files: sha256, else the JSON paths whose values differ.

Bags: IDENTICAL when the MCAP files have the same sha256. Two runs of one experiment and seed never
are: the graph is several processes, so what differs between runs of the same code is
- when the recorder received each message (log_time, publish_time, and metadata.yaml's start and
  duration, which follow from them), in the sim time of a 100 Hz /clock;
- /tf and /tf_static, which the recorder derives from the messages in the order they arrive: the
  same transforms, in another order (/tf_static re-sends the whole static set each time: its last
  message is compared, and the count);
- the order of the topics in metadata.yaml (the recorder's discovery order);
- /plan/trajectory's header.stamp: the planner stamps a plan with the wall time it was made;
- /diagnostics' real_time_factor and process_cpu_s: the simulator's measurements of the machine;
- /diagnostics' commands_received, command_waits and command_wait_wall_s: how many /hip_trajectory
  windows the simulator had taken by that status, and how often (and how long, in wall time) it held
  its clock for a window that was late. The gait node sends each window ahead of its time, so these
  follow delivery; the simulator holds sim time while it waits, so the run is the same (the windows
  are compared on /hip_trajectory, sim time without a command in uncovered_s);
- /plan/summary's atlas: where the atlas file is on the machine that ran the planner (a campaign's
  run on a Dask worker reads its copy of the campaign's atlas from the worker's own folder); what the
  atlas holds shows in every other key of the plan.
EQUIVALENT: apart from those, every topic has the same messages (CDR bytes) in the same order, and
the same schemas and channels. Anything else is reported as a difference.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _json_diff(a: Any, b: Any, path: str, out: list[str]) -> None:
    if type(a) is not type(b):
        out.append(f'{path or "/"}: {a!r} != {b!r}')
    elif isinstance(a, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                out.append(f'{path}/{key}: only in {"B" if key not in a else "A"}')
            else:
                _json_diff(a[key], b[key], f'{path}/{key}', out)
    elif isinstance(a, list):
        if len(a) != len(b):
            out.append(f'{path}: {len(a)} vs {len(b)} items')
        for i, (x, y) in enumerate(zip(a, b, strict=False)):
            _json_diff(x, y, f'{path}[{i}]', out)
    elif a != b:
        out.append(f'{path}: {a!r} != {b!r}')


def compare_atlas(a: Path, b: Path) -> list[str]:
    if sha256(a) == sha256(b):
        return []
    diffs: list[str] = []
    _json_diff(json.loads(a.read_text()), json.loads(b.read_text()), '', diffs)
    return diffs or ['bytes differ, JSON values equal (formatting)']


def _mcap_contents(path: Path) -> dict[str, Any]:
    from mcap.reader import make_reader

    with path.open('rb') as f:
        reader = make_reader(f)
        header = reader.get_header()
        messages: dict[str, list[tuple[int, int, bytes]]] = defaultdict(list)
        schemas: dict[str, tuple[str, str, bytes]] = {}
        channels: dict[str, tuple[str, str, tuple[tuple[str, str], ...]]] = {}
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            messages[channel.topic].append((message.log_time, message.publish_time, message.data))
            if schema is not None:
                schemas[schema.name] = (schema.name, schema.encoding, schema.data)
            channels[channel.topic] = (channel.message_encoding, schema.name if schema else '',
                                       tuple(sorted(channel.metadata.items())))
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        attachments = {a.name: a.data for a in reader.iter_attachments()}
    return {'header': (header.profile, header.library), 'messages': messages, 'schemas': schemas,
            'channels': channels, 'metadata': metadata, 'attachments': attachments}


#: Fields that carry wall-clock or machine measurements (see the module docstring).
WALL_CLOCK_KEYS = frozenset({'real_time_factor', 'process_cpu_s', 'command_wait_wall_s'})
DELIVERY_KEYS = frozenset({'commands_received', 'command_waits'})  # /diagnostics: follow message delivery
LOCATION_KEYS = frozenset({'atlas'})  # /plan/summary: a file path on the machine that ran
UNORDERED_TOPICS = frozenset({'/tf'})


def _normalised(topic: str, msgtype: str, data: list[bytes]) -> list[Any]:
    """The messages of one topic with the run-dependent parts removed (module docstring)."""
    if topic in UNORDERED_TOPICS:
        return sorted(data)
    if topic == '/tf_static':
        return [len(data), data[-1] if data else b'']
    if topic not in ('/plan/trajectory', '/diagnostics', '/plan/summary'):
        return data
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    out: list[Any] = []
    for raw in data:
        msg = store.deserialize_cdr(raw, msgtype)
        if topic == '/plan/trajectory':
            out.append(repr(msg).replace(repr(msg.header.stamp), 'STAMP'))
        elif topic == '/plan/summary':
            out.append((msg.name, msg.level, msg.message, msg.hardware_id,
                        [(kv.key, kv.value) for kv in msg.values if kv.key not in LOCATION_KEYS]))
        else:
            out.append([(s.name, s.level, s.message, [(kv.key, kv.value) for kv in s.values
                                                      if kv.key not in WALL_CLOCK_KEYS | DELIVERY_KEYS])
                        for s in msg.status])
    return out


def compare_mcap(a: Path, b: Path) -> tuple[str, list[str]]:
    """('IDENTICAL' | 'EQUIVALENT' | 'DIFFER', what differs)."""
    if sha256(a) == sha256(b):
        return 'IDENTICAL', []
    ca, cb = _mcap_contents(a), _mcap_contents(b)
    diffs: list[str] = []
    tolerated: list[str] = []
    for topic in sorted(set(ca['messages']) | set(cb['messages'])):
        ma, mb = ca['messages'].get(topic, []), cb['messages'].get(topic, [])
        if len(ma) != len(mb):
            diffs.append(f'{topic}: {len(ma)} vs {len(mb)} messages')
            continue
        times = sum(x[:2] != y[:2] for x, y in zip(ma, mb, strict=True))
        if times:
            tolerated.append(f'{topic}: receive times differ in {times} of {len(ma)}')
        da, db = [m[2] for m in ma], [m[2] for m in mb]
        if da == db:
            continue
        msgtype = ca['channels'][topic][1] if topic in ca['channels'] else ''
        if _normalised(topic, msgtype, da) == _normalised(topic, msgtype, db):
            tolerated.append(f'{topic}: equal but for order, wall-clock, delivery or file-location fields')
        else:
            bad = [k for k, (x, y) in enumerate(zip(da, db, strict=True)) if x != y]
            diffs.append(f'{topic}: data differs in {len(bad)} of {len(da)} messages (first #{bad[0]})')
    for part in ('header', 'schemas', 'channels', 'metadata', 'attachments'):
        if ca[part] != cb[part]:
            diffs.append(f'MCAP {part} differ')
    if diffs:
        return 'DIFFER', diffs
    return 'EQUIVALENT', tolerated


def _bags(root: Path) -> dict[str, Path]:
    """Relative path -> bag directory (a directory with an .mcap file)."""
    if any(root.glob('*.mcap')):
        return {'.': root}
    return {str(p.parent.relative_to(root)): p.parent for p in sorted(root.rglob('*.mcap'))}


_METADATA_TIMES = ('nanoseconds_since_epoch:', 'nanoseconds:')  # start and duration: receive times


def _metadata_without_times(path: Path) -> Any:
    """metadata.yaml without its receive times, the topics in name order."""
    import yaml

    info = yaml.safe_load(path.read_text())['rosbag2_bagfile_information']
    for key in ('duration', 'starting_time'):
        info.pop(key, None)
    for f in info.get('files', []):
        f.pop('duration', None)
        f.pop('starting_time', None)
    info['topics_with_message_count'] = sorted(info.get('topics_with_message_count', []),
                                               key=lambda e: e['topic_metadata']['name'])
    return info


def compare_bag_dirs(a: Path, b: Path) -> tuple[str, list[str]]:
    verdicts: list[str] = []
    notes: list[str] = []
    fa, fb = a / 'metadata.yaml', b / 'metadata.yaml'
    if fa.is_file() != fb.is_file():
        verdicts.append('DIFFER')
        notes.append('metadata.yaml: only in one bag')
    elif fa.is_file() and fa.read_bytes() != fb.read_bytes():
        la, lb = fa.read_text().splitlines(), fb.read_text().splitlines()
        changed = [(x.strip(), y.strip()) for x, y in zip(la, lb, strict=False) if x != y]
        same = _metadata_without_times(fa) == _metadata_without_times(fb)
        verdicts.append('EQUIVALENT' if same else 'DIFFER')
        notes.append(f'metadata.yaml: {len(changed)} lines differ'
                     + (' (start, duration, topic order only)' if same else f', e.g. {changed[:2]}'))
    ma, mb = sorted(p.name for p in a.glob('*.mcap')), sorted(p.name for p in b.glob('*.mcap'))
    if ma != mb:
        verdicts.append('DIFFER')
        notes.append(f'MCAP files {ma} vs {mb}')
    for name in sorted(set(ma) & set(mb)):
        verdict, what = compare_mcap(a / name, b / name)
        verdicts.append(verdict)
        notes += [f'{name}: {d}' for d in what]
    for v in ('DIFFER', 'EQUIVALENT'):
        if v in verdicts:
            return v, notes
    return 'IDENTICAL', notes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('a', type=Path)
    parser.add_argument('b', type=Path)
    args = parser.parse_args(argv)
    a, b = args.a, args.b
    results: dict[str, tuple[str, list[str]]] = {}
    if a.is_file() and b.is_file():
        diffs = compare_atlas(a, b)
        results[a.name] = ('DIFFER', diffs) if diffs else ('IDENTICAL', [f'sha256 {sha256(a)[:16]}'])
    else:
        bags_a, bags_b = _bags(a), _bags(b)
        if not bags_a:
            print(f'{a}: no bags', file=sys.stderr)
            return 2
        for k in sorted(set(bags_a) | set(bags_b)):
            if k in bags_a and k in bags_b:
                results[k] = compare_bag_dirs(bags_a[k], bags_b[k])
            else:
                results[k] = ('DIFFER', [f'only in {"A" if k in bags_a else "B"}'])
    for name, (verdict, notes) in sorted(results.items()):
        print(f'{verdict} {name}')
        for note in notes:
            print(f'    {note}')
    return 1 if any(v == 'DIFFER' for v, _ in results.values()) else 0


if __name__ == '__main__':
    try:
        sys.exit(main())
    except BrokenPipeError:  # output piped into head
        sys.stderr.close()
