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
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tdrslip_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
