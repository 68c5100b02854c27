"""Replay a recorded bag into a live ROS graph (``tdrslip bag play``), as ``ros2 bag play`` would.

rosbag2 is not on the registries, so this is the project's player. The bag is read with
:class:`tdrslip_ros.io.bags.PlaySource` (log-time order, QoS from the stored offered profiles); each
topic gets an rclpy publisher of its recorded type with :func:`tdrslip_ros.io.bags.playback_qos`, and
the CDR bytes are published as they are (rclpy's ``Publisher.publish(bytes)`` goes to
``publish_raw``: no deserialising, the payload arrives bit for bit).

Timing: a message logged at ``t`` is due ``(t - t_start) / rate`` seconds of wall time after the
pass started; the player sleeps until then and publishes, so the recorded spacing is kept (at
``rate``) as long as publishing keeps up (``benchmarks/bag_play.py`` measures how far it does).
``clock_hz`` publishes ``/clock`` at that many Hz of wall time, carrying the bag time being played,
so nodes with ``use_sim_time`` follow the recording; a ``/clock`` recorded in the bag is then not
replayed (one source of time). With a start offset, what each latched (transient-local) topic held
at that moment is published first, so late joiners still get the latched state.

Publisher histories (the bags store no depth: rmw does not report it) are deep enough for a
reader behind an unthrottled playback (tdrslip_ros.io.bags.PLAY_DEPTH, PLAY_DEPTH_LATCHED).

Stopping: SIGINT (Ctrl-C) and SIGTERM end playback between two messages; the result says so.
"""

from __future__ import annotations

import math
import queue
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from types import FrameType
from typing import Any, Final

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from tdrslip_ros.graph import CLOCK_TOPIC
from tdrslip_ros.io.bags import OfferedQos, PlaySource, playback_qos, select_topics
from tdrslip_ros.nodes.recorder import _message_class

DEFAULT_CLOCK_HZ: Final = 40.0  # ros2 bag play --clock's default
_CLOCK_QOS: Final = QoSProfile(depth=10)  # as the simulator publishes it; best-effort readers match
_INFINITE_NS: Final = 2**63 - 1  # rosbag2's infinite duration; rclpy's is Duration() (rmw default)
_LAG_BIN_S: Final = 1e-4  # lag histogram resolution
_LAG_BINS: Final = 100_000  # up to 10 s; later ones count in the last bin (the max is kept exactly)
_PROGRESS_PERIOD_S: Final = 0.1
READ_AHEAD: Final = 8192  # messages read ahead of the play loop (~4 chunks of an experiment bag)
READ_BATCH: Final = 256
_SWITCH_INTERVAL_S: Final = 2e-4  # the read-ahead thread yields the GIL this often (Python's default: 5 ms)
_ACK_TIMEOUT_S: Final = 5.0  # at the end, for the reliable readers' acknowledgements (a vanished one never)


class PlayError(ValueError):
    """Bad playback options; the message names the option."""


@dataclass(frozen=True)
class PlayOptions:
    rate: float = 1.0  # x the recorded speed
    clock_hz: float | None = None  # publish /clock at this wall-time rate; None = not at all
    topics: Sequence[str] = ()  # empty = every topic
    exclude: Sequence[str] = ()
    loop: bool = False
    start_offset_s: float = 0.0  # skip this much of the bag's start
    wait_for_subscribers_s: float = 0.0  # before playing, wait up to this long for every topic's subscriber
    progress: bool = False

    def check(self) -> None:
        if not (math.isfinite(self.rate) and self.rate > 0.0):
            msg = f'--rate must be a number > 0 (got {self.rate})'
            raise PlayError(msg)
        if self.clock_hz is not None and not (math.isfinite(self.clock_hz) and self.clock_hz > 0.0):
            msg = f'--clock must be a rate in Hz > 0 (got {self.clock_hz})'
            raise PlayError(msg)
        if not (math.isfinite(self.start_offset_s) and self.start_offset_s >= 0.0):
            msg = f'--start-offset must be >= 0 s (got {self.start_offset_s})'
            raise PlayError(msg)
        if not (math.isfinite(self.wait_for_subscribers_s) and self.wait_for_subscribers_s >= 0.0):
            msg = f'--wait-for-subscribers must be >= 0 s (got {self.wait_for_subscribers_s})'
            raise PlayError(msg)


@dataclass
class PlayResult:
    counts: dict[str, int] = field(default_factory=dict)  # messages published per topic
    passes: int = 0  # complete passes over the bag
    played_s: float = 0.0  # bag time played, over all passes
    wall_s: float = 0.0  # on the schedule: from each pass's start to its last message, summed
    interrupted: str = ''  # the stop signal's name, '' if playback ran to its end
    skipped: dict[str, str] = field(default_factory=dict)  # topic -> why it is not played
    waited_for: tuple[str, ...] = ()  # topics still without a subscriber when playback began
    lag_max_s: float = 0.0
    _lags: list[int] = field(default_factory=lambda: [0] * _LAG_BINS, repr=False)

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())

    def add_lag(self, lag_s: float) -> None:
        """How late (wall seconds) one message went out against its due time."""
        lag_s = max(0.0, lag_s)
        self.lag_max_s = max(self.lag_max_s, lag_s)
        self._lags[min(_LAG_BINS - 1, int(lag_s / _LAG_BIN_S))] += 1

    def lag_quantile(self, q: float) -> float:
        """Upper edge of the lag histogram bin holding quantile ``q`` (0..1) of the messages."""
        total = sum(self._lags)
        if total == 0:
            return 0.0
        rank, seen = q * total, 0
        for i, n in enumerate(self._lags):
            seen += n
            if seen >= rank:
                return min(self.lag_max_s, (i + 1) * _LAG_BIN_S)
        return self.lag_max_s


def _policy(enum: Any, name: str) -> Any:
    return enum[name.upper()] if name.upper() in enum.__members__ else enum.SYSTEM_DEFAULT


def _duration(ns: int) -> Duration:
    return Duration(nanoseconds=ns) if 0 < ns < _INFINITE_NS else Duration()


def qos_profile(qos: OfferedQos) -> QoSProfile:
    """An rclpy QoSProfile from a stored (rosbag2) profile."""
    return QoSProfile(
        history=_policy(HistoryPolicy, qos.history),
        depth=max(1, qos.depth),
        reliability=_policy(ReliabilityPolicy, qos.reliability),
        durability=_policy(DurabilityPolicy, qos.durability),
        deadline=_duration(qos.deadline_ns),
        lifespan=_duration(qos.lifespan_ns),
        liveliness=_policy(LivelinessPolicy, qos.liveliness),
        liveliness_lease_duration=_duration(qos.liveliness_lease_duration_ns),
    )


class _ReadAhead:
    """Reads messages in a thread, up to READ_AHEAD ahead of the play loop, in batches.

    Opening a chunk (zstd, then Python record parsing) blocks for several ms; in the play loop's
    own thread that delayed every message due meanwhile (docs/decisions.md, Issue 17). The thread
    works while the loop sleeps; the loop waits at most the interpreter's switch interval (lowered
    by :meth:`BagPlayer.play`) for it. Batches of READ_BATCH wake the thread once per batch, not
    once per message.
    """

    def __init__(self, messages: Iterator[tuple[str, int, bytes]]) -> None:
        self._queue: queue.Queue[list[tuple[str, int, bytes]] | None] = queue.Queue(
            maxsize=READ_AHEAD // READ_BATCH)
        self._stop = threading.Event()
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._run, args=(messages,), name='bag-read-ahead',
                                        daemon=True)
        self._thread.start()

    def wait_ready(self, timeout_s: float = 2.0) -> None:
        """Return once the read-ahead is full, the thread ended or ``timeout_s`` passed. (Ordering
        by log time opens every chunk that overlaps the first messages' time, e.g. one holding a
        late latched message logged at t = 0, before the first message comes out.)"""
        deadline = time.monotonic() + timeout_s
        while not self._queue.full() and self._thread.is_alive() and time.monotonic() < deadline:
            time.sleep(0.002)

    def _put(self, item: list[tuple[str, int, bytes]] | None) -> bool:
        while not self._stop.is_set():
            try:
                self._queue.put(item, timeout=0.1)
                return True
            except queue.Full:
                continue
        return False

    def _run(self, messages: Iterator[tuple[str, int, bytes]]) -> None:
        batch: list[tuple[str, int, bytes]] = []
        try:
            for item in messages:
                batch.append(item)
                if len(batch) >= READ_BATCH:
                    if not self._put(batch):
                        return
                    batch = []
            if batch and not self._put(batch):
                return
        except BaseException as exc:  # handed to the play loop, raised there
            self._error = exc
        self._put(None)

    def __iter__(self) -> Iterator[tuple[str, int, bytes]]:
        get = self._queue.get
        while (batch := get()) is not None:
            yield from batch
        if self._error is not None:
            raise self._error

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=1.0)


class _Stop(Exception):
    """Raised by the signal handler between two bytecodes of the play loop."""


class BagPlayer:
    """Publishers for the selected topics of one bag, and the timed play loop.

    ``context``: the rclpy context to create the node in (rclpy's default one if None).
    """

    def __init__(self, source: PlaySource, options: PlayOptions, *, context: Any = None,
                 node_name: str = 'bag_player') -> None:
        options.check()
        self.source = source
        self.options = options
        offset_ns = round(options.start_offset_s * 1e9)
        if source.duration_ns and offset_ns > source.duration_ns:
            msg = (f'--start-offset {options.start_offset_s} s is past the end of the bag '
                   f'({source.duration_ns / 1e9:.3f} s)')
            raise PlayError(msg)
        self.start_ns = source.start_ns + offset_ns
        topics = select_topics(list(source.topics), options.topics, options.exclude)
        self.result = PlayResult()
        if options.clock_hz is not None and CLOCK_TOPIC in topics:
            topics.remove(CLOCK_TOPIC)
            self.result.skipped[CLOCK_TOPIC] = 'the recorded /clock is replaced by --clock'
        self.node: Node = rclpy.create_node(node_name, context=context, enable_rosout=False,
                                            start_parameter_services=False)
        self.publishers: dict[str, Any] = {}
        for topic in topics:
            spec = source.topics[topic].spec
            try:
                msg_class = _message_class(spec.msgtype)
            except (ImportError, AttributeError, ValueError) as exc:
                self.result.skipped[topic] = f'no Python type support for {spec.msgtype!r} ({exc})'
                continue
            qos = qos_profile(playback_qos(spec.offered_qos))
            self.publishers[topic] = self.node.create_publisher(msg_class, topic, qos)
        self.clock_pub = (self.node.create_publisher(Clock, CLOCK_TOPIC, _CLOCK_QOS)
                          if options.clock_hz is not None else None)
        self._clock_msg = Clock()

    @property
    def topics(self) -> list[str]:
        return list(self.publishers)

    def wait_for_subscribers(self, timeout_s: float) -> tuple[str, ...]:
        """Wait until every played topic, and /clock if it is published, has a subscriber (or
        ``timeout_s``); the topics without. (Each reader matches on its own: on a loaded machine a
        node's /clock reader has matched seconds after its other readers.)"""
        pubs = dict(self.publishers)
        if self.clock_pub is not None:
            pubs[CLOCK_TOPIC] = self.clock_pub
        deadline = time.monotonic() + timeout_s
        while True:
            missing = tuple(t for t, p in pubs.items() if p.get_subscription_count() == 0)
            if not missing or time.monotonic() >= deadline:
                return missing
            time.sleep(0.02)

    def _publish_clock(self, bag_ns: int) -> None:
        assert self.clock_pub is not None
        self._clock_msg.clock.sec, self._clock_msg.clock.nanosec = divmod(bag_ns, 1_000_000_000)
        self.clock_pub.publish(self._clock_msg)

    def play(self, on_progress: Callable[[int, float], None] | None = None) -> PlayResult:
        """Play (every pass with ``loop``) until the end or a stop signal.

        ``on_progress(pass, bag seconds played in this pass)`` is called about every 0.1 s.
        """
        result = self.result
        previous = {s: signal.signal(s, self._on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        switch_interval = sys.getswitchinterval()
        sys.setswitchinterval(_SWITCH_INTERVAL_S)
        try:
            if self.options.wait_for_subscribers_s > 0:
                result.waited_for = self.wait_for_subscribers(self.options.wait_for_subscribers_s)
            while True:
                self._pass(result, on_progress)
                result.passes += 1
                if not self.options.loop:
                    break
            # Reliable readers get what is still in flight before the publishers go away.
            deadline = time.monotonic() + _ACK_TIMEOUT_S
            for pub in self.publishers.values():
                pub.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic())))
        except _Stop as stop:
            result.interrupted = str(stop)
        finally:
            sys.setswitchinterval(switch_interval)
            for s, handler in previous.items():
                signal.signal(s, handler)
        return result

    def _on_signal(self, signum: int, frame: FrameType | None) -> None:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # one stop is enough; the second would be a traceback
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise _Stop(signal.Signals(signum).name)

    def _pass(self, result: PlayResult, on_progress: Callable[[int, float], None] | None) -> None:
        source, start_ns = self.source, self.start_ns
        latched = [t for t in self.publishers if source.topics[t].latched]
        history = source.latest(latched, start_ns) if start_ns > source.start_ns else []
        reader = _ReadAhead(source.messages(list(self.publishers), start_ns=start_ns))
        try:
            reader.wait_ready()  # the first chunk is open before the clock of the pass starts
            self._timed(result, on_progress, history, reader)
        finally:
            reader.close()

    def _timed(self, result: PlayResult, on_progress: Callable[[int, float], None] | None,
               history: list[tuple[str, int, bytes]], messages: Iterable[tuple[str, int, bytes]]) -> None:
        opts = self.options
        start_ns, rate = self.start_ns, opts.rate
        pubs = self.publishers
        counts = result.counts
        clock_period = 1.0 / opts.clock_hz if opts.clock_hz else math.inf
        perf, sleep = time.perf_counter, time.sleep
        wall0 = perf()
        if self.clock_pub is not None:
            self._publish_clock(start_ns)
        clock_ns = start_ns
        next_tick = wall0 + clock_period
        next_report = wall0
        for topic, _, data in history:
            pubs[topic].publish(data)
            counts[topic] = counts.get(topic, 0) + 1
        last_ns = start_ns
        try:
            for topic, log_ns, data in messages:
                due = wall0 + (log_ns - start_ns) * 1e-9 / rate
                while True:
                    now = perf()
                    if next_tick <= now:  # a clock tick is due: the bag time now, never past this message
                        clock_ns = max(clock_ns, min(log_ns, start_ns + round((now - wall0) * rate * 1e9)))
                        self._publish_clock(clock_ns)
                        next_tick += clock_period
                        if next_tick <= now:  # fell behind: skip the missed ticks
                            next_tick = now + clock_period
                        continue
                    if on_progress is not None and now >= next_report:
                        on_progress(result.passes, (last_ns - start_ns) * 1e-9)
                        next_report = now + _PROGRESS_PERIOD_S
                    wake = min(due, next_tick)
                    if wake <= now:
                        break
                    sleep(wake - now)
                pubs[topic].publish(data)
                result.add_lag(perf() - due)
                counts[topic] = counts.get(topic, 0) + 1
                last_ns = log_ns
            if self.clock_pub is not None:
                self._publish_clock(max(clock_ns, last_ns))
        finally:
            result.played_s += (last_ns - start_ns) * 1e-9
            result.wall_s += perf() - wall0
        if on_progress is not None:
            on_progress(result.passes, (last_ns - start_ns) * 1e-9)

    def close(self) -> None:
        self.node.destroy_node()

