"""rosbag2 bags on MCAP storage: a streaming writer, salvage of a crashed recording, a summary.

A bag is a directory holding ``metadata.yaml`` (rosbag2 version 9) and one ``<dir>_0.mcap``
file in the ``ros2`` MCAP profile: schemas in ``ros2msg`` encoding, messages as CDR bytes, each
channel's metadata carrying ``offered_qos_profiles`` (YAML) and ``topic_type_hash`` as rosbag2
writes them. Both rosbags' ``AnyReader`` and mcap_ros2's reader read such bags, and a latched
(transient-local) topic replays latched because its offered QoS is stored.

Why mcap's ``Writer`` and not rosbags' (both are fast enough, docs/decisions.md "Issue 14" has the
figures): control over chunks. mcap's writer takes a chunk size and a ``flush()``; here closed
chunks go to the file unbuffered the moment they close, so a writer that is killed loses only its
open chunk (at most ``chunk_size`` bytes of records, or what arrived since the last
:meth:`BagWriter.flush`).

:func:`salvage` turns what such a killed writer left (an MCAP file without footer or summary,
usually no ``metadata.yaml``) into a valid bag holding every message of every complete chunk.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from itertools import chain
from pathlib import Path
from types import TracebackType
from typing import Any, Final, Self

import yaml
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Footer, Message, MessageIndex, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer

MCAP_MAGIC: Final = b'\x89MCAP0\r\n'
ROS2_PROFILE: Final = 'ros2'
ROSBAG2_VERSION: Final = 9
COMPRESSIONS: Final = ('none', 'lz4', 'zstd')
_COMPRESSION_TYPES: Final = {
    'none': CompressionType.NONE,
    'lz4': CompressionType.LZ4,
    'zstd': CompressionType.ZSTD,
}
# A Message record's opcode, length and fixed fields (channel id, sequence, log and publish time),
# as mcap's Message.write lays them out field by field.
_MESSAGE_HEAD: Final = struct.Struct('<BQHIQQ')
_MESSAGE_FIELDS: Final = 2 + 4 + 8 + 8
_INDEX_HEAD: Final = struct.Struct('<BQHI')  # MessageIndex: opcode, length, channel id, records' length
_INFINITE_S: Final = 9223372036  # rosbag2's infinite duration: 2**63 - 1 ns as sec + nsec
_INFINITE_NS: Final = 854775807


class BagError(Exception):
    """A bag cannot be written, read or salvaged; the message names the file."""


def _duration(ns: int) -> dict[str, int]:
    if ns <= 0 or ns >= 2**63 - 1:
        return {'sec': _INFINITE_S, 'nsec': _INFINITE_NS} if ns > 0 else {'sec': 0, 'nsec': 0}
    return {'sec': ns // 1_000_000_000, 'nsec': ns % 1_000_000_000}


@dataclass(frozen=True)
class OfferedQos:
    """One publisher's QoS as rosbag2 (version 9) stores it; policies are lower-case names."""

    reliability: str = 'reliable'
    durability: str = 'volatile'
    history: str = 'keep_last'
    depth: int = 10
    deadline_ns: int = 0
    lifespan_ns: int = 0
    liveliness: str = 'automatic'
    liveliness_lease_duration_ns: int = 0

    def as_dict(self) -> dict[str, Any]:
        return {
            'history': self.history,
            'depth': self.depth,
            'reliability': self.reliability,
            'durability': self.durability,
            'deadline': _duration(self.deadline_ns),
            'lifespan': _duration(self.lifespan_ns),
            'liveliness': self.liveliness,
            'liveliness_lease_duration': _duration(self.liveliness_lease_duration_ns),
            'avoid_ros_namespace_conventions': False,
        }

    @classmethod
    def from_dict(cls, dct: Mapping[str, Any]) -> OfferedQos:
        def ns(key: str) -> int:
            value = dct.get(key) or {}
            return int(value.get('sec', 0)) * 1_000_000_000 + int(value.get('nsec', 0))

        return cls(
            reliability=str(dct.get('reliability', 'reliable')),
            durability=str(dct.get('durability', 'volatile')),
            history=str(dct.get('history', 'keep_last')),
            depth=int(dct.get('depth', 10)),
            deadline_ns=ns('deadline'),
            lifespan_ns=ns('lifespan'),
            liveliness=str(dct.get('liveliness', 'automatic')),
            liveliness_lease_duration_ns=ns('liveliness_lease_duration'),
        )


def dump_qos(profiles: Sequence[OfferedQos]) -> str:
    """The ``offered_qos_profiles`` string stored in an MCAP channel's metadata."""
    return yaml.safe_dump([p.as_dict() for p in profiles], default_flow_style=False, sort_keys=False)


def parse_qos(text: str | Sequence[Mapping[str, Any]] | None) -> tuple[OfferedQos, ...]:
    """Inverse of :func:`dump_qos`; also takes the already-parsed list of metadata.yaml."""
    if not text:
        return ()
    items = yaml.safe_load(text) if isinstance(text, str) else text
    if not isinstance(items, list):
        return ()
    return tuple(OfferedQos.from_dict(x) for x in items if isinstance(x, dict))


@dataclass(frozen=True)
class TopicSpec:
    """What a bag stores about one topic besides its messages."""

    name: str
    msgtype: str  # e.g. 'sensor_msgs/msg/JointState'
    msgdef: str  # ros2msg text with its dependencies, as rosbag2 stores it
    type_hash: str = ''  # 'RIHS01_<hex>'
    offered_qos: tuple[OfferedQos, ...] = ()


def message_definition(msgtype: str, search_paths: Sequence[Path] = ()) -> tuple[str, str]:
    """The ros2msg definition (with dependencies) and RIHS01 hash of a message type.

    Types of the standard Jazzy interfaces come from rosbags' type store; others are read from
    ``<prefix>/share/<pkg>/msg/<Name>.msg`` under ``search_paths`` (AMENT_PREFIX_PATH entries).
    """
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    pending = [msgtype]
    while pending:
        name = pending.pop()
        if name in store.fielddefs:
            continue
        pkg, _, short = name.partition('/msg/')
        for prefix in search_paths:
            path = Path(prefix) / 'share' / pkg / 'msg' / f'{short}.msg'
            if path.is_file():
                types = get_types_from_msg(path.read_text(encoding='utf8'), name)
                store.register(types)
                pending.extend(_referenced(types[name][1]))
                break
        else:
            msg = f'no message definition for {name!r}: not a Jazzy type and no {pkg}/msg/{short}.msg found'
            raise BagError(msg)
    text, _ = store.generate_msgdef(msgtype, ros_version=2)
    return str(text), str(store.hash_rihs01(msgtype))


def _referenced(fields: Sequence[tuple[str, Any]]) -> list[str]:
    """Message type names a rosbags field list refers to (directly or as array elements)."""
    out: list[str] = []

    def walk(desc: Any) -> None:
        kind, rest = desc
        if getattr(kind, 'name', '') == 'NAME':
            out.append(str(rest))
        elif isinstance(rest, tuple) and rest and isinstance(rest[0], tuple):
            walk(rest[0])

    for _, desc in fields:
        walk(desc)
    return out


class _UnbufferedFile:
    """A write-only file without user-space buffering, so a closed chunk survives a SIGKILL."""

    def __init__(self, path: Path) -> None:
        self._raw = open(path, 'xb', buffering=0)  # closed by BagWriter.close

    def write(self, data: bytes) -> int:
        view = memoryview(data)
        while view.nbytes:
            written = self._raw.write(view)
            view = view[written or 0 :]
        return len(data)

    def tell(self) -> int:
        return self._raw.tell()

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self._raw.close()


class _Closing:
    """A context manager that calls ``close()`` on exit (the writer and the play source)."""

    def close(self) -> None:
        raise NotImplementedError

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()


@dataclass
class _TopicState:
    spec: TopicSpec
    channel_id: int
    count: int = 0


class _MessageIndex(MessageIndex):
    """mcap's MessageIndex record, written with one pack instead of two calls per message."""

    def write(self, stream: Any) -> None:
        n = len(self.records)
        stream.write(_INDEX_HEAD.pack(Opcode.MESSAGE_INDEX, 2 + 4 + 16 * n, self.channel_id, 16 * n))
        stream.write(struct.pack(f'<{2 * n}Q', *chain.from_iterable(self.records)))


class BagWriter(_Closing):
    """Writes one rosbag2 bag (MCAP storage) from already-serialized CDR messages.

    Use as a context manager or call :meth:`close`; leaving the ``with`` block on an exception
    still closes the bag (so whatever was recorded stays readable).
    """

    def __init__(
        self,
        path: Path | str,
        *,
        chunk_size: int = 1 << 20,
        compression: str = 'zstd',
    ) -> None:
        self.path = Path(path)
        if compression not in _COMPRESSION_TYPES:
            msg = f'compression must be one of {", ".join(COMPRESSIONS)}, not {compression!r}'
            raise ValueError(msg)
        if chunk_size < 1:
            msg = f'chunk_size must be positive, not {chunk_size}'
            raise ValueError(msg)
        try:
            self.path.mkdir(parents=True)
        except FileExistsError:
            msg = f'{self.path} exists already; a bag is never written into an existing path'
            raise BagError(msg) from None
        self.storage_path = self.path / f'{self.path.name}_0.mcap'
        self._file = _UnbufferedFile(self.storage_path)
        self._writer = Writer(
            self._file,  # type: ignore[arg-type]  # duck-typed stream
            chunk_size=chunk_size,
            compression=_COMPRESSION_TYPES[compression],
        )
        self._writer.start(profile=ROS2_PROFILE, library='tdrslip_hexapod')
        # mcap's own state, for write()'s fast path (mcap is pinned: constraints.txt)
        self._stats = self._writer._Writer__statistics  # type: ignore[attr-defined]
        self._chunk = self._writer._Writer__chunk_builder  # type: ignore[attr-defined]
        self._finalize_chunk = self._writer._Writer__finalize_chunk  # type: ignore[attr-defined]
        self._chunk_size = chunk_size
        self._schemas: dict[str, int] = {}
        self._topics: dict[int, _TopicState] = {}
        self._start = 2**63 - 1
        self._end = 0
        self._closed = False

    def add_topic(self, spec: TopicSpec) -> int:
        """Register a topic; returns the channel id to pass to :meth:`write`."""
        schema_id = self._schemas.get(spec.msgtype)
        if schema_id is None:
            schema_id = self._writer.register_schema(
                name=spec.msgtype, encoding='ros2msg', data=spec.msgdef.encode()
            )
            self._schemas[spec.msgtype] = schema_id
        channel_id: int = self._writer.register_channel(
            topic=spec.name,
            message_encoding='cdr',
            schema_id=schema_id,
            metadata={
                'offered_qos_profiles': dump_qos(spec.offered_qos),
                'topic_type_hash': spec.type_hash,
            },
        )
        self._topics[channel_id] = _TopicState(spec, channel_id)
        return channel_id

    def write(self, channel_id: int, log_time: int, data: bytes, publish_time: int | None = None) -> None:
        """Append one message (CDR bytes) with its log time in nanoseconds.

        Writes the same bytes as mcap's ``Writer.add_message`` (test/ros/test_bag_writer.py compares
        them) without its per-message Message object and field-by-field packing, which cost a
        quarter of the recorder's CPU (docs/decisions.md, Issue 16, item 6).
        """
        if publish_time is None:
            publish_time = log_time
        stats = self._stats
        if stats.message_count == 0 or log_time < stats.message_start_time:
            stats.message_start_time = log_time
        if log_time > stats.message_end_time:
            stats.message_end_time = log_time
        stats.channel_message_counts[channel_id] += 1
        stats.message_count += 1
        chunk = self._chunk
        if chunk.num_messages == 0 or log_time < chunk.message_start_time:
            chunk.message_start_time = log_time
        if log_time > chunk.message_end_time:
            chunk.message_end_time = log_time
        buffer = chunk.record_writer._buffer  # a new BytesIO after every chunk
        index = chunk.message_indices.get(channel_id)
        if index is None:
            index = chunk.message_indices[channel_id] = _MessageIndex(channel_id=channel_id, records=[])
        offset = buffer.tell()
        index.records.append((log_time, offset))
        chunk.num_messages += 1
        buffer.write(_MESSAGE_HEAD.pack(Opcode.MESSAGE, _MESSAGE_FIELDS + len(data), channel_id, 0,
                                        log_time, publish_time))
        buffer.write(data)
        if offset + _MESSAGE_HEAD.size + len(data) > self._chunk_size:
            self._finalize_chunk()
        self._topics[channel_id].count += 1
        if log_time < self._start:
            self._start = log_time
        if log_time > self._end:
            self._end = log_time

    def flush(self) -> None:
        """Close the open chunk now (bounds what a SIGKILL loses)."""
        self._writer.flush()  # type: ignore[no-untyped-call]

    @property
    def counts(self) -> dict[str, int]:
        """Messages written so far, per topic."""
        out: dict[str, int] = {}
        for state in self._topics.values():
            out[state.spec.name] = out.get(state.spec.name, 0) + state.count
        return out

    @property
    def message_count(self) -> int:
        return sum(s.count for s in self._topics.values())

    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        """Write the MCAP summary and footer, then ``metadata.yaml``. Idempotent."""
        if self._closed:
            return
        self._closed = True
        self._writer.finish()  # type: ignore[no-untyped-call]
        self._file.close()
        write_metadata(
            self.path,
            [self.storage_path.name],
            [(s.spec, s.count) for s in self._topics.values()],
            start=self._start,
            end=self._end,
        )


def write_metadata(
    bag: Path,
    files: Sequence[str],
    topics: Sequence[tuple[TopicSpec, int]],
    *,
    start: int,
    end: int,
) -> Path:
    """Write ``bag/metadata.yaml`` (rosbag2 version 9, storage mcap) atomically."""
    count = sum(n for _, n in topics)
    if count == 0:
        start, end = 0, 0
    duration = max(0, end - start)
    info = {
        'version': ROSBAG2_VERSION,
        'storage_identifier': 'mcap',
        'duration': {'nanoseconds': duration},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': count,
        'topics_with_message_count': [
            {
                'topic_metadata': {
                    'name': spec.name,
                    'type': spec.msgtype,
                    'serialization_format': 'cdr',
                    'offered_qos_profiles': [q.as_dict() for q in spec.offered_qos],
                    'type_description_hash': spec.type_hash,
                },
                'message_count': n,
            }
            for spec, n in topics
        ],
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': list(files),
        'files': [
            {
                'path': name,
                'starting_time': {'nanoseconds_since_epoch': start},
                'duration': {'nanoseconds': duration},
                'message_count': count,
            }
            for name in files
        ],
        'custom_data': {},
        'ros_distro': 'jazzy',
    }
    path = bag / 'metadata.yaml'
    tmp = path.with_suffix('.yaml.tmp')
    tmp.write_text(yaml.safe_dump({'rosbag2_bagfile_information': info}, sort_keys=False), 'utf8')
    os.replace(tmp, path)
    return path


def find_storage(path: Path | str) -> Path:
    """The MCAP file of a bag: ``path`` itself if a file, else the one ``*.mcap`` in the directory."""
    path = Path(path)
    if path.is_file():
        candidates = [path]
    elif path.is_dir():
        candidates = sorted(path.glob('*.mcap'))
        if not candidates:
            msg = f'{path}: no bag here (no .mcap file)'
            raise BagError(msg)
        if len(candidates) > 1:
            names = ', '.join(c.name for c in candidates)
            msg = f'{path}: more than one .mcap file ({names}); pass the file'
            raise BagError(msg)
    else:
        msg = f'{path}: no such file or directory'
        raise BagError(msg)
    storage = candidates[0]
    with storage.open('rb') as bio:
        magic = bio.read(len(MCAP_MAGIC))
    if magic != MCAP_MAGIC:
        msg = f'{storage}: not an MCAP file (bad magic {magic[:8]!r})'
        raise BagError(msg)
    return storage


@dataclass
class ScanResult:
    """What a linear scan of an MCAP file found before its end (or before damage)."""

    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    complete_chunks: int = 0
    complete: bool = False  # the footer was reached
    stopped_by: str = ''  # why the scan ended early, if it did


# Errors a truncated or damaged record can raise in mcap's stream reader and decompressors.
_DAMAGE = (McapError, struct.error, ValueError, EOFError, RuntimeError, KeyError)


def scan(storage: Path, result: ScanResult) -> Iterator[Message]:
    """Yield every message of every complete chunk (and unchunked message) in file order.

    Fills ``result`` as it goes; stops quietly at the first truncated or damaged record.
    """
    with storage.open('rb') as bio:
        reader = StreamReader(bio, emit_chunks=True)
        records = reader.records
        while True:
            try:
                record = next(records)
                inner = breakup_chunk(record, validate_crc=True) if isinstance(record, Chunk) else [record]
            except StopIteration:
                return
            except _DAMAGE as exc:
                result.stopped_by = f'{type(exc).__name__}: {exc}'.rstrip(': ')
                return
            if isinstance(record, Chunk):
                result.complete_chunks += 1
            for item in inner:
                if isinstance(item, Schema):
                    result.schemas[item.id] = item
                elif isinstance(item, Channel):
                    result.channels[item.id] = item
                elif isinstance(item, Message):
                    yield item
            if isinstance(record, Footer):
                result.complete = True
                return


def _read_metadata(bag: Path) -> dict[str, Any]:
    path = bag / 'metadata.yaml'
    if not path.is_file():
        return {}
    try:
        data = yaml.safe_load(path.read_text('utf8'))
        info = data['rosbag2_bagfile_information']
    except (yaml.YAMLError, KeyError, TypeError) as exc:
        msg = f'{path}: not a rosbag2 metadata file ({exc})'
        raise BagError(msg) from None
    return dict(info) if isinstance(info, dict) else {}


def _topic_spec(channel: Channel, schemas: Mapping[int, Schema], known: Mapping[str, Any]) -> TopicSpec:
    schema = schemas.get(channel.schema_id)
    meta = known.get(channel.topic, {})
    qos_text = channel.metadata.get('offered_qos_profiles') or meta.get('offered_qos_profiles')
    return TopicSpec(
        name=channel.topic,
        msgtype=schema.name if schema else str(meta.get('type', '')),
        msgdef=schema.data.decode() if schema else '',
        type_hash=channel.metadata.get('topic_type_hash') or str(meta.get('type_description_hash', '')),
        offered_qos=parse_qos(qos_text),
    )


@dataclass(frozen=True)
class SalvageReport:
    source: Path
    output: Path
    counts: dict[str, int]  # recovered messages per topic
    complete_chunks: int
    source_complete: bool  # the source had its footer (nothing was lost)
    stopped_by: str  # why the scan stopped before a footer

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


def salvage(
    source: Path | str, output: Path | str | None = None, *, chunk_size: int = 1 << 20
) -> SalvageReport:
    """Rewrite what a killed recorder left into a valid bag at ``output``.

    ``source`` is a bag directory or its MCAP file; ``output`` (must not exist) defaults to
    ``<source dir>-salvaged``. Every message of every complete chunk is kept with its log and
    publish times; the open chunk at the time of the kill is gone (it was never written).
    """
    storage = find_storage(source)
    bag = storage.parent
    out = Path(output) if output is not None else bag.with_name(f'{bag.name}-salvaged')
    if out.exists():
        msg = f'{out} exists already; choose another --out'
        raise BagError(msg)
    known = {
        t['topic_metadata']['name']: t['topic_metadata']
        for t in _read_metadata(bag).get('topics_with_message_count', [])
        if isinstance(t, dict) and 'topic_metadata' in t
    }
    result = ScanResult()
    channel_map: dict[int, int] = {}
    with BagWriter(out, chunk_size=chunk_size) as writer:
        for message in scan(storage, result):
            new_id = channel_map.get(message.channel_id)
            if new_id is None:
                channel = result.channels.get(message.channel_id)
                if channel is None:  # a message before its channel: damaged file
                    continue
                new_id = writer.add_topic(_topic_spec(channel, result.schemas, known))
                channel_map[message.channel_id] = new_id
            writer.write(new_id, message.log_time, message.data, message.publish_time)
        counts = writer.counts
    return SalvageReport(
        source=storage,
        output=out,
        counts=counts,
        complete_chunks=result.complete_chunks,
        source_complete=result.complete,
        stopped_by=result.stopped_by,
    )


@dataclass(frozen=True)
class TopicInfo:
    name: str
    msgtype: str
    count: int
    durability: str  # of the first offered QoS profile, '' if none stored


@dataclass(frozen=True)
class BagInfo:
    storage: Path
    topics: tuple[TopicInfo, ...]
    start_ns: int
    end_ns: int
    chunks: int
    complete: bool  # False: no summary (a killed recording); counts are of complete chunks

    @property
    def message_count(self) -> int:
        return sum(t.count for t in self.topics)


def bag_info(path: Path | str) -> BagInfo:
    """Topics, types and message counts of a bag, from its MCAP summary (or a scan if it has none)."""
    storage = find_storage(path)
    summary = None
    with storage.open('rb') as bio:
        try:
            summary = make_reader(bio).get_summary()
        except (*_DAMAGE, OSError):  # OSError: shorter than a footer, the reader seeks before byte 0
            summary = None
    if summary is not None and summary.statistics is not None:
        stats = summary.statistics
        topics = tuple(
            TopicInfo(
                name=ch.topic,
                msgtype=summary.schemas[ch.schema_id].name if ch.schema_id in summary.schemas else '',
                count=int(stats.channel_message_counts.get(cid, 0)),
                durability=_durability(ch.metadata),
            )
            for cid, ch in sorted(summary.channels.items())
        )
        return BagInfo(
            storage, topics, int(stats.message_start_time), int(stats.message_end_time),
            int(stats.chunk_count), complete=True,
        )
    result = ScanResult()
    counts: dict[int, int] = {}
    start, end = 2**63 - 1, 0
    for message in scan(storage, result):
        counts[message.channel_id] = counts.get(message.channel_id, 0) + 1
        start = min(start, message.log_time)
        end = max(end, message.log_time)
    topics = tuple(
        TopicInfo(
            name=ch.topic,
            msgtype=result.schemas[ch.schema_id].name if ch.schema_id in result.schemas else '',
            count=counts.get(cid, 0),
            durability=_durability(ch.metadata),
        )
        for cid, ch in sorted(result.channels.items())
    )
    return BagInfo(storage, topics, start if counts else 0, end, result.complete_chunks, result.complete)


def _durability(metadata: Mapping[str, str]) -> str:
    profiles = parse_qos(metadata.get('offered_qos_profiles'))
    return profiles[0].durability if profiles else ''


# --- playback (tdrslip bag play) ------------------------------------------------------------------

@dataclass(frozen=True)
class PlayTopic:
    """One topic of a bag opened for playback."""

    spec: TopicSpec
    count: int

    @property
    def latched(self) -> bool:
        return playback_qos(self.spec.offered_qos).durability == 'transient_local'


# History depth when the bag does not know it: rmw reports no history or depth for remote
# publishers, so the recorder stores 'unknown' / 0 (as rosbag2 does).
# Latched: ROS's default depth, as the simulator offers /diagnostics. A late joiner gets up to the
# last 10 (the newest last); with 1, two latched messages in quick succession overwrote each other
# before a busy reader had acknowledged the first.
PLAY_DEPTH_LATCHED: Final = 10
# A reliable keep-last writer drops what a lagging reader has not acknowledged once its history is
# full: deep enough that a recorder behind an unthrottled playback loses nothing (as the simulator's
# sensor topics).
PLAY_DEPTH: Final = 10000


def playback_qos(offered: Sequence[OfferedQos]) -> OfferedQos:
    """The QoS to republish a topic with, from its recorded publishers' offered profiles.

    The strictest offer matches the most subscriptions (a reliable, transient-local writer also
    serves best-effort and volatile readers), so every subscriber the recorded publishers served is
    served again: reliable if any publisher was, transient local if any was, the deepest history.
    No profile stored (e.g. a bag written by mcap_ros2): reliable, volatile. An unknown history
    becomes keep_last PLAY_DEPTH_LATCHED (transient local) or PLAY_DEPTH deep.
    """
    first = offered[0] if offered else OfferedQos(history='unknown', depth=0)
    qos = first
    if any(q != first for q in offered):
        known = [q.depth for q in offered if q.history == 'keep_last' and q.depth > 0]
        history = ('keep_all' if any(q.history == 'keep_all' for q in offered)
                   else 'keep_last' if known else first.history)
        qos = replace(
            first,
            reliability='reliable' if any(q.reliability == 'reliable' for q in offered)
            else first.reliability,
            durability='transient_local' if any(q.durability == 'transient_local' for q in offered)
            else first.durability,
            history=history,
            depth=max(known, default=0),
        )
    if qos.history == 'keep_all' or (qos.history == 'keep_last' and qos.depth > 0):
        return qos
    depth = PLAY_DEPTH_LATCHED if qos.durability == 'transient_local' else PLAY_DEPTH
    return replace(qos, history='keep_last', depth=depth)


def select_topics(
    available: Sequence[str], topics: Sequence[str] = (), exclude: Sequence[str] = ()
) -> list[str]:
    """The topics to play: ``topics`` (all when empty) minus ``exclude``, in bag order.

    A name that is not in the bag raises BagError naming it and listing what the bag has.
    """
    known = set(available)
    unknown = [t for t in (*topics, *exclude) if t not in known]
    if unknown:
        has = ', '.join(available) or 'no topics'
        what = 'topic' if len(unknown) == 1 else 'topics'
        msg = f'{what} {", ".join(unknown)} not in the bag (it has {has})'
        raise BagError(msg)
    wanted = set(topics) if topics else known
    return [t for t in available if t in wanted and t not in set(exclude)]


class PlaySource(_Closing):
    """A closed bag (directory, bare ``.mcap``, or the output of :func:`salvage`) read for
    playback: its topics with their stored QoS, and messages in log-time order.

    Reads the MCAP summary (channels, schemas, statistics, chunk indexes), so a file without one
    (a killed recorder) is refused with the salvage command to run. ``metadata.yaml`` fills in
    QoS profiles a channel lacks, as :func:`salvage` does.
    """

    def __init__(self, path: Path | str) -> None:
        self.storage = find_storage(path)
        self._file = self.storage.open('rb')
        try:
            self._reader = make_reader(self._file)
            summary = self._reader.get_summary()
        except _DAMAGE as exc:
            summary, why = None, f'{type(exc).__name__}: {exc}'
        except BaseException:
            self._file.close()
            raise
        else:
            why = 'no MCAP summary'
        if summary is None or summary.statistics is None:
            self._file.close()
            msg = f'{self.storage}: not a closed bag ({why}); run: tdrslip bag salvage {path}'
            raise BagError(msg)
        meta_dir = self.storage.parent if Path(path).is_file() else Path(path)
        try:
            known = {
                t['topic_metadata']['name']: t['topic_metadata']
                for t in _read_metadata(meta_dir).get('topics_with_message_count', [])
                if isinstance(t, dict) and 'topic_metadata' in t
            }
        except BagError:
            self._file.close()
            raise
        stats = summary.statistics
        topics: dict[str, PlayTopic] = {}
        for cid, channel in sorted(summary.channels.items()):
            count = int(stats.channel_message_counts.get(cid, 0))
            if channel.topic in topics:  # several channels of one topic (rosbag2 writes one)
                old = topics[channel.topic]
                topics[channel.topic] = PlayTopic(old.spec, old.count + count)
                continue
            topics[channel.topic] = PlayTopic(_topic_spec(channel, summary.schemas, known), count)
        self.topics: dict[str, PlayTopic] = topics
        self.start_ns = int(stats.message_start_time)
        self.end_ns = int(stats.message_end_time)

    @property
    def duration_ns(self) -> int:
        return max(0, self.end_ns - self.start_ns)

    def messages(
        self, topics: Sequence[str], *, start_ns: int | None = None, end_ns: int | None = None
    ) -> Iterator[tuple[str, int, bytes]]:
        """(topic, log time in ns, CDR bytes) in log-time order, log times in [start_ns, end_ns)."""
        if not topics:
            return
        for _, channel, message in self._reader.iter_messages(
            topics=list(topics), starting_at=start_ns, ending_before=end_ns, log_time_order=True
        ):
            yield channel.topic, int(message.log_time), bytes(message.data)

    def latest(self, topics: Sequence[str], before_ns: int) -> list[tuple[str, int, bytes]]:
        """What a transient-local publisher of each topic would still hold at ``before_ns``: its
        last ``depth`` messages logged before then, in log-time order."""
        kept: dict[str, list[tuple[str, int, bytes]]] = {}
        for item in self.messages(topics, end_ns=before_ns):
            history = kept.setdefault(item[0], [])
            history.append(item)
            depth = max(1, playback_qos(self.topics[item[0]].spec.offered_qos).depth)
            if len(history) > depth:
                del history[0]
        return sorted((m for h in kept.values() for m in h), key=lambda m: m[1])

    def close(self) -> None:
        self._file.close()
