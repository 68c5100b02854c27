"""recorder_node: records ROS 2 topics into a rosbag2 bag (metadata.yaml + MCAP storage).

Subscribes with ``raw=True`` so the CDR bytes go straight to the writer
(:class:`tdrslip_ros.io.bags.BagWriter`), and matches each topic's publishers' QoS the way
rosbag2 does: transient local + reliable if every publisher is transient local (so a latched
message published before the recorder started is still recorded), best effort as soon as one
publisher is best effort. The publishers' offered QoS profiles are stored in the bag, so latched
topics replay latched. Log times come from the node clock: with ``use_sim_time:=true`` they
are simulation times (discovery and flushing run on wall time, so they go on while /clock waits).

Throughput: each subscription callback drains the queues of every recorded topic (up to
DRAIN_MAX messages a topic, DRAIN_ROUNDS rounds) with take_message instead of returning to the
executor per message, reads the clock's handle instead of building a Time per message, and the
bag writer packs records itself. What loses messages at high rates is the transport, not this
loop: a reader whose receive thread waits for the CPU overflows Fast DDS's shared-memory queues
(config/fastdds_loopback.xml sizes them). Figures: docs/decisions.md, Issue 16, item 6
(benchmarks/recorder.py).

Parameters (all read-only; bad values stop the node at start-up with a one-line error):
  topics              string[]  topics to record; empty = every topic of the graph, re-discovered
                                every ``discovery_period_s`` so late publishers are caught
  exclude             string[]  topics never recorded when ``topics`` is empty
  output              string    bag directory, must not exist; '' = results/bags/<timestamp>
  discovery_period_s  double    how often the graph is searched for new topics (0.1 s, as rosbag2)
  chunk_size          int       MCAP chunk size in bytes (uncompressed records)
  flush_period_s      double    close the open chunk at least this often; 0 = only when full
  compression         string    chunk compression: none, lz4 or zstd
  queue_depth         int       subscription queue depth (KEEP_LAST)
  batch_wait_s        double    after a message, wait this long (wall time) and then drain every
                                queue; the sensor topics trickle in a message at a time, and one
                                executor wake-up per message (~0.1-0.3 ms of CPU) cost the recorder
                                half a core at the experiment's 3x real time; 10 ms spans several of the
                                simulator's bursts (docs/decisions.md, issue 16); log times lag
                                arrival by up to that; 0 = no wait
  tf                  bool      write /tf and /tf_static into the bag (default true), derived from
                                /robot_description, /odom, /joint_states and /force_plates, which are
                                then recorded too (`tdrslip_ros.io.tf_frames`: no tf2_msgs type support
                                is installable, so nothing publishes tf over DDS); /joint_states taken
                                before the URDF get their /tf when it comes

Stopping: SIGINT and SIGTERM close the bag cleanly (MCAP summary and footer, metadata.yaml,
exit code 0). A SIGKILL cannot be caught: the MCAP file is left without summary or footer
and without metadata.yaml, and the open chunk is lost - it lives only in memory until it is
closed. Closed chunks are written unbuffered at once, so the loss is bounded by one chunk: at
most ``chunk_size`` bytes of message records (about chunk_size / (CDR size + 31 B) messages)
and at most ``flush_period_s`` seconds of data, whichever is less, plus whatever was still
queued in the middleware. At the experiment's load (~0.73 MB of records per simulated second,
real-time factor 3) a 1 MiB chunk closes every ~0.5 s of wall time, so a SIGKILL loses about
1.4 s of simulated time (~5k messages); lower chunk_size to lose less.
``tdrslip bag salvage DIR`` turns such a file into a valid bag holding every message of every
closed chunk.
"""

from __future__ import annotations

from tdrslip_ros.nodes import spinning

spinning.note_stop_signals()  # before the slow imports, so a stop signal during start-up exits cleanly

import importlib
import os
import sys
import time
from pathlib import Path
from typing import Any

import rclpy
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from tdrslip_ros.graph import (
    DESCRIPTION_TOPIC,
    JOINT_STATES_TOPIC,
    ODOM_FRAME,
    ODOM_TOPIC,
    PLATES_TOPIC,
    TF_STATIC_TOPIC,
    TF_TOPIC,
)
from tdrslip_ros.io.bags import COMPRESSIONS, BagError, BagWriter, OfferedQos, TopicSpec, message_definition
from tdrslip_ros.io.tf_frames import (
    TF_TYPE,
    JointStateReader,
    TfWriter,
    odometry_pose,
)

DEFAULT_EXCLUDE = ['/rosout', '/parameter_events']
WAIT_LOG_PERIOD_S = 5.0  # wall seconds between "waiting for publishers" log lines
TF_SOURCES = (DESCRIPTION_TOPIC, ODOM_TOPIC, JOINT_STATES_TOPIC, PLATES_TOPIC)  # what /tf is derived from
DRAIN_MAX = 256  # messages taken from one topic per drain round before the next topic's turn
FINAL_DRAIN_S = 5.0  # at most this long writing what is still queued when the recorder stops
TF_PENDING_MAX = 10_000  # /joint_states kept for /tf while no URDF has come (20 s at 500 Hz)
#: The header stamp of the /tf_static it writes: static transforms hold at every time (tf2 ignores
#: their stamps), and a fixed stamp keeps a bag independent of when the URDF reached the recorder.
STATIC_STAMP_NS = 0
DRAIN_ROUNDS = 8  # rounds over all topics per callback before the executor (and /clock) gets a turn


def _offered(profile: QoSProfile) -> OfferedQos:
    """A publisher's QoS (from get_publishers_info_by_topic) in rosbag2's vocabulary."""
    return OfferedQos(
        reliability=profile.reliability.name.lower(),
        durability=profile.durability.name.lower(),
        history=profile.history.name.lower(),
        depth=int(profile.depth),
        deadline_ns=int(profile.deadline.nanoseconds),
        lifespan_ns=int(profile.lifespan.nanoseconds),
        liveliness=profile.liveliness.name.lower(),
        liveliness_lease_duration_ns=int(profile.liveliness_lease_duration.nanoseconds),
    )


def subscription_qos(offered: list[QoSProfile], depth: int) -> QoSProfile:
    """The subscription QoS that matches every publisher (rosbag2's adaptation rule)."""
    reliable = bool(offered) and all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
    latched = bool(offered) and all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


def _message_class(msgtype: str) -> type:
    pkg, kind, name = msgtype.split('/')
    return getattr(importlib.import_module(f'{pkg}.{kind}'), name)  # type: ignore[no-any-return]


def _topic_name(name: str) -> str:
    return name if name.startswith('/') else '/' + name


class RecorderNode(Node):
    """Subscribes to the requested topics as they appear and writes every message to a bag."""

    def __init__(self) -> None:
        super().__init__('recorder')
        self.add_on_set_parameters_callback(self._validate)
        ro = {'read_only': True}
        self.declare_parameter('topics', Parameter.Type.STRING_ARRAY, ParameterDescriptor(
            description='topics to record; empty = every topic, re-discovered periodically', **ro))
        self.declare_parameter('exclude', DEFAULT_EXCLUDE, ParameterDescriptor(
            description='topics not recorded when topics is empty', **ro))
        self.declare_parameter('output', '', ParameterDescriptor(
            description="bag directory (must not exist); '' = results/bags/<timestamp>", **ro))
        # 0.1 s as rosbag2's --polling-interval: a publisher that lives a few seconds (a short
        # run started after the recorder) is subscribed to early in its life, latched data too.
        self.declare_parameter('discovery_period_s', 0.1, ParameterDescriptor(
            description='period of the search for new topics and publishers [s]',
            floating_point_range=[FloatingPointRange(from_value=0.05, to_value=60.0)], **ro))
        self.declare_parameter('chunk_size', 1 << 20, ParameterDescriptor(
            description='MCAP chunk size [bytes]; a SIGKILL loses at most the open chunk',
            integer_range=[IntegerRange(from_value=1024, to_value=1 << 30)], **ro))
        self.declare_parameter('flush_period_s', 1.0, ParameterDescriptor(
            description='close the open chunk at least this often [s]; 0 = only when full',
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=3600.0)], **ro))
        self.declare_parameter('compression', 'zstd', ParameterDescriptor(
            description=f'chunk compression: {", ".join(COMPRESSIONS)}', **ro))
        self.declare_parameter('queue_depth', 10000, ParameterDescriptor(
            description='subscription queue depth (KEEP_LAST)',
            integer_range=[IntegerRange(from_value=1, to_value=1_000_000)], **ro))
        self.declare_parameter('batch_wait_s', 0.01, ParameterDescriptor(
            description='wait this long after a message before draining every queue [s]; 0 = no wait',
            floating_point_range=[FloatingPointRange(from_value=0.0, to_value=0.1)], **ro))
        self.declare_parameter('tf', True, ParameterDescriptor(
            description='write /tf and /tf_static derived from ' + ', '.join(TF_SOURCES) + ' (recorded too)',
            **ro))

        try:
            topics = list(self.get_parameter('topics').value)
        except rclpy.exceptions.ParameterUninitializedException:
            topics = []
        self._topics = {_topic_name(t) for t in topics}
        self._tf = TfWriter() if bool(self.get_parameter('tf').value) else None
        if self._tf is not None and self._topics:
            self._topics |= set(TF_SOURCES)
        self._exclude = {_topic_name(t) for t in self.get_parameter('exclude').value}
        self._depth = int(self.get_parameter('queue_depth').value)
        self._batch_wait = float(self.get_parameter('batch_wait_s').value)
        output = str(self.get_parameter('output').value)
        if not output:
            output = os.path.join('results', 'bags', time.strftime('%Y%m%d-%H%M%S'))
        self._search_paths = [Path(p) for p in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]
        self._writer = BagWriter(
            output,
            chunk_size=int(self.get_parameter('chunk_size').value),
            compression=str(self.get_parameter('compression').value),
        )
        try:
            self._start()
        except BaseException:
            self._writer.close()
            raise

    def _start(self) -> None:
        # topic -> (subscription, message class, bag channel), in subscription order
        self._recording: dict[str, tuple[Any, Any, Any]] = {}
        self._hooks: dict[int, Any] = {}  # channel -> what derives /tf from its messages
        self._tf_channels: tuple[int, int] | None = None
        # /joint_states taken before /robot_description (the two are subscribed and matched in
        # either order): (stamp, names, positions), turned into /tf when the URDF arrives
        self._tf_pending: list[tuple[int, tuple[str, ...], tuple[float, ...]]] = []
        self._skipped: set[str] = set()
        self._last_wait_log = -WAIT_LOG_PERIOD_S
        # The node clock's rcl handle: its get_now() is Clock.now() without the Time object built
        # around it, which cost as much as the bag write per message (same value, also in sim time).
        self._clock_handle = self.get_clock().handle
        # Discovery and flushing run on wall time: under use_sim_time a paused or not yet
        # started /clock must not stop them.
        wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(float(self.get_parameter('discovery_period_s').value), self._discover, clock=wall)
        flush_period = float(self.get_parameter('flush_period_s').value)
        if flush_period > 0:
            self.create_timer(flush_period, self._writer.flush, clock=wall)
        what = ', '.join(sorted(self._topics)) if self._topics else 'every topic'
        self.get_logger().info(f'recording {what} into {self._writer.path}')
        self._discover()

    @property
    def path(self) -> Path:
        return self._writer.path

    def _validate(self, params: list[Parameter]) -> SetParametersResult:
        for param in params:
            reason = self._check(param)
            if reason:
                return SetParametersResult(successful=False, reason=f'parameter {param.name!r}: {reason}')
        return SetParametersResult(successful=True)

    @staticmethod
    def _check(param: Parameter) -> str:
        value = param.value
        if param.name == 'output' and value and Path(value).exists():
            return f'{value} exists already (a bag is never written into an existing path)'
        if param.name == 'compression' and value not in COMPRESSIONS:
            return f'{value!r} is not one of {", ".join(COMPRESSIONS)}'
        if param.name in ('topics', 'exclude') and value is not None:
            for name in value:
                if not name or any(c.isspace() for c in name):
                    return f'{name!r} is not a topic name'
        return ''

    def _discover(self) -> None:
        """Subscribe to every wanted topic that has publishers and no subscription yet."""
        self._subscribe_new()
        missing = sorted(self._topics - set(self._recording) - self._skipped)
        if missing and time.monotonic() - self._last_wait_log > WAIT_LOG_PERIOD_S:
            self._last_wait_log = time.monotonic()
            self.get_logger().info(f'waiting for publishers of {", ".join(missing)}')

    def _subscribe_new(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self._recording or topic in self._skipped:
                continue
            if self._topics:
                if topic not in self._topics:
                    continue
            elif topic in self._exclude or any(part.startswith('_') for part in topic.split('/')):
                continue
            publishers = self.get_publishers_info_by_topic(topic)
            if not publishers:
                continue
            self._subscribe(topic, types[0], publishers)

    def _subscribe(self, topic: str, msgtype: str, publishers: list) -> None:  # type: ignore[type-arg]
        try:
            msg_class = _message_class(msgtype)
            msgdef, rihs01 = message_definition(msgtype, self._search_paths)
        except (ImportError, AttributeError, ValueError, BagError) as exc:
            self.get_logger().warning(f'not recording {topic} [{msgtype}]: {exc}')
            self._skipped.add(topic)
            return
        offered = [p.qos_profile for p in publishers]
        type_hash = str(publishers[0].topic_type_hash) or rihs01
        spec = TopicSpec(topic, msgtype, msgdef, type_hash, tuple(_offered(q) for q in offered))
        channel = self._writer.add_topic(spec)
        qos = subscription_qos(offered, self._depth)
        write = self._writer.write
        clock = self._clock_handle
        self._add_tf_hook(topic, msg_class, channel)
        hooks = self._hooks

        def on_message(data: bytes) -> None:
            with clock:
                now = clock.get_now().nanoseconds
            write(channel, now, data)
            hook = hooks.get(channel)
            if hook is not None:
                hook(data, now)
            if self._batch_wait > 0.0:
                time.sleep(self._batch_wait)  # let more arrive: one executor wake-up for many
            self._drain()

        subscription = self.create_subscription(msg_class, topic, on_message, qos, raw=True)
        self._recording[topic] = (subscription, msg_class, channel)
        self.get_logger().info(
            f'recording {topic} [{msgtype}] {qos.reliability.name.lower()} {qos.durability.name.lower()}'
        )

    def _drain(self) -> bool:
        """Write what else is queued on every recorded topic, without a trip through the executor
        per message (its wait-set rebuild and coroutine wrapping cost ~3x the write; the sensor
        topics arrive interleaved, so draining only the woken topic still cost a wake-up each).
        True if it took anything."""
        write = self._writer.write
        clock = self._clock_handle
        hooks = self._hooks
        took = False
        with clock:
            now = clock.get_now
            for _ in range(DRAIN_ROUNDS):
                taken_any = False
                for subscription, msg_class, channel in self._recording.values():
                    handle = subscription.handle
                    hook = hooks.get(channel)
                    with handle:
                        take = handle.take_message
                        for _ in range(DRAIN_MAX):
                            taken = take(msg_class, True)
                            if taken is None:
                                break
                            taken_any = True
                            t = now().nanoseconds
                            write(channel, t, taken[0])
                            if hook is not None:
                                hook(taken[0], t)
                if not taken_any:
                    return took
                took = True
        return took

    # ------------------------------------------------------------------ /tf and /tf_static

    def _tf_channel(self, static: bool) -> int:
        if self._tf_channels is None:
            msgdef, rihs01 = message_definition(TF_TYPE, self._search_paths)
            latched = OfferedQos(reliability='reliable', durability='transient_local', depth=1)
            add = self._writer.add_topic
            self._tf_channels = (add(TopicSpec(TF_TOPIC, TF_TYPE, msgdef, rihs01, (OfferedQos(depth=100),))),
                                 add(TopicSpec(TF_STATIC_TOPIC, TF_TYPE, msgdef, rihs01, (latched,))))
            self.get_logger().info(f'writing {TF_TOPIC} and {TF_STATIC_TOPIC} into the bag')
        return self._tf_channels[1 if static else 0]

    def _add_tf_hook(self, topic: str, msg_class: Any, channel: int) -> None:
        """Derive /tf from this topic's messages (`TfWriter`), if it is one of TF_SOURCES."""
        tf = self._tf
        if tf is None or topic not in TF_SOURCES:
            return
        from rclpy.serialization import deserialize_message

        write = self._writer.write

        def stamp_ns(msg: Any) -> int:
            return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)

        pending = self._tf_pending

        def on_description(data: bytes, now: int) -> None:
            tf.set_urdf(deserialize_message(data, msg_class).data)
            write(self._tf_channel(True), now, tf.static(STATIC_STAMP_NS))
            for stamp, names, positions in pending:
                out = tf.joints(stamp, names, positions)
                if out is not None:
                    write(self._tf_channel(False), now, out)
            pending.clear()

        def on_plates(data: bytes, now: int) -> None:
            tf.set_plates(deserialize_message(data, msg_class).data)
            write(self._tf_channel(True), now, tf.static(STATIC_STAMP_NS))

        def on_odom(data: bytes, now: int) -> None:
            pose = odometry_pose(data)
            if pose is None:
                msg = deserialize_message(data, msg_class)
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                pose = (stamp_ns(msg), msg.header.frame_id, msg.child_frame_id,
                        (p.x, p.y, p.z, q.x, q.y, q.z, q.w))
            stamp, frame, child, v = pose
            template = tf.template([(frame or ODOM_FRAME, child)])
            write(self._tf_channel(False), now, template.fill(stamp, [(v[:3], v[3:])]))

        reader = JointStateReader()

        def on_joints(data: bytes, now: int) -> None:
            state = reader.read(data)
            if state is None:
                msg = deserialize_message(data, msg_class)
                state = (stamp_ns(msg), tuple(msg.name), tuple(msg.position))
            stamp, names, positions = state
            if not tf.moving:  # before the (latched) URDF: its /tf once the URDF is here
                if len(pending) < TF_PENDING_MAX:
                    pending.append(state)
                return
            out = tf.joints(stamp, names, positions)
            if out is not None:
                write(self._tf_channel(False), now, out)

        hooks = {DESCRIPTION_TOPIC: on_description, PLATES_TOPIC: on_plates, ODOM_TOPIC: on_odom,
                 JOINT_STATES_TOPIC: on_joints}
        self._hooks[channel] = hooks[topic]

    def close(self) -> None:
        """Write what the subscriptions still hold, then close the bag (summary, footer,
        metadata.yaml). Idempotent."""
        # A stop signal ends the spin between callbacks: the messages that came in since (a
        # simulator's last ones, acknowledged by this node's DDS reader before it exited) are
        # still queued here.
        deadline = time.monotonic() + FINAL_DRAIN_S
        while not self._writer.closed and self.context.ok() and time.monotonic() < deadline and self._drain():
            pass
        self._writer.close()
        counts = self._writer.counts
        print(
            f'recorder: wrote {sum(counts.values())} messages on {len(counts)} topics to {self._writer.path}',
            file=sys.stderr,
        )


def main(args: list[str] | None = None) -> int:
    spinning.init(args, 'recorder')
    node: RecorderNode | None = None
    status = 0
    try:
        node = RecorderNode()
        # The default executor. rclpy.experimental.EventsExecutor (the gait node's; it fires
        # sim-time and steady timers in this rclpy) is not tried here: _drain takes messages
        # outside the executor, whose events count on one take each.
        spinning.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (rclpy.exceptions.ParameterException, BagError, ValueError) as exc:
        text = str(exc).split('Reason: ', 1)[-1]  # rclpy's prefix says nothing the reason does not
        print(f'recorder_node: error: {text}', file=sys.stderr)
        status = 2
    finally:
        if node is not None:
            node.close()
        spinning.exit_if_teardown_hangs(status, 'recorder_node')  # the bag is closed: nothing to lose
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return status


if __name__ == '__main__':
    sys.exit(main())
