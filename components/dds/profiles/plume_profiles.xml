<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 profiles of plume-swarm. Embedded into the binaries at build
  time (components/CMakeLists.txt) and loaded before any participant exists;
  set PLUME_DDS_PROFILES=/path/to/file.xml to load another file instead.

  Participants:
    plume_shm  shared memory only: every component of a run on one host (default).
    plume_udp  UDPv4 (plus shared memory between local peers) for runs across
               hosts. maxInitialPeersRange is raised from 2.9's default of 4,
               which silently stops discovery past four participants per host.
  Writers / readers:
    plume_reliable  reliable, volatile: the lock-step topics and events. The
                    reader keeps all until taken; the writer keeps the last 32
                    per instance (lock-step has one in flight per vehicle) so
                    unacknowledged samples cannot fill the shared-memory segment.
    plume_latched   reliable, transient-local: RunInfo, RunStatus, VehicleAnnounce,
                    for late joiners. The writer keeps its last sample; the
                    reader keeps all until taken: the topics are unkeyed, so a
                    reader's KEEP_LAST 1 would hold one sample for all writers
                    together, and of several announces matched at once (two
                    vehicles, a scorer, any other peer) all but the last
                    would be lost and the run would never start.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>plume_shm_transport</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>plume_udp_transport</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="plume_shm">
      <rtps>
        <userTransports>
          <transport_id>plume_shm_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="plume_udp">
      <rtps>
        <userTransports>
          <transport_id>plume_udp_transport</transport_id>
          <transport_id>plume_shm_transport</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="plume_reliable">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="plume_reliable">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
    </data_reader>

    <data_writer profile_name="plume_latched">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
    </data_writer>
    <data_reader profile_name="plume_latched">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
    </data_reader>
  </profiles>
</dds>
