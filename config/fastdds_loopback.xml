<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS profile of every node an experiment starts (tdrslip_ros.experiment): UDP only on
     127.0.0.1 and shared memory, so a campaign on a shared network can neither be seen nor joined.
     Discovery multicast, too, goes out and comes in on the loopback interface only. The
     orchestrator sets FASTRTPS_DEFAULT_PROFILES_FILE (Fast DDS 2.x; FASTDDS_ from 3.0) and
     ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT, which leaves discovery to this profile:
     LOCALHOST makes rmw_fastrtps add sockets on 0.0.0.0 and the host's address again. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <!-- Shared memory with room for a busy reader: a sender's messages wait in its segment and
           their descriptors in the reader's port until the reader's receive thread runs. With
           Fast DDS's 512 kB segment and 512-descriptor port, a recorder descheduled for a few tens
           of ms at 15-20k msg/s lost messages (a depth-10 publisher cannot repair them; the
           simulator's deep history resends them, at a CPU cost); with both larger: none lost
           (docs/decisions.md, Issue 16, item 6). Both are needed. -->
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
        <port_queue_capacity>8192</port_queue_capacity>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tdrslip_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <!-- A node started into a running graph (the planner, last) is announced 20 times 50 ms
             apart instead of Fast DDS's 5 x 100 ms: with those, the others often found it only at
             its next periodic announcement, ~3 s later (docs/decisions.md, Issue 16: runs without
             start-up cost). -->
        <builtin>
          <discovery_config>
            <initialAnnouncements>
              <count>20</count>
              <period><sec>0</sec><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <!-- Every writer repeats its heartbeat every 50 ms instead of Fast DDS's 3 s while samples
         are unacknowledged: the simulator waits for its subscribers' acknowledgements before it
         exits (so the recorder has the run's last messages), and the final /diagnostics status
         was acknowledged only at a later heartbeat (docs/decisions.md, Issue 16: the end of a
         run). -->
    <data_writer profile_name="tdrslip_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
  </profiles>
</dds>
