<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 profiles of plume-swarm. Embedded into the binaries at build
  time (components/CMakeLists.txt) and loaded before any participant exists;
  set PLUME_DDS_PROFILES=/path/to/file.xml to load another file instead.

  Participants:
    plume_shm  shared memory only: every component of a run on one host (default).
    plume_udp  UDPv4 only, for runs across hosts, network namespaces and
               vendors (no shared memory: two network namespaces share /dev/shm,
               so Fast DDS would bypass the network between them, and other
               vendors cannot use Fast DDS's segments). maxInitialPeersRange
               is raised from 2.9's default of 4, which silently stops
               discovery past four participants per host. Its unicast
               discovery peers (localhost and the peers option) are set at run time
               (components/dds/discovery.h).
  Writers / readers:
    plume_reliable  reliable, volatile: the lock-step topics and events. The
                    reader keeps all until taken; the writer keeps up to 4096
                    unacknowledged samples per instance. Lock-step has one
                    answer in flight for the world, but the scorer is not on
                    the lock-step's path: on a loaded host it falls behind, and
                    what it has not got when the writer drops a sample is lost
                    for good (a GAP; with 32, a scorer paused for 0.3 s lost
                    328 periods of a vehicle's answers, and a loaded one
                    recorded another first time near the source than the
                    in-process bus). 4096 rounds is seconds of lag; volatile
                    samples leave the history once every reader acknowledged
                    them, so the depth costs memory only while a reader lags.
                    nackSupressionDuration 10 ms: with Fast DDS's 0 every sample
                    sent to a reader wakes the writer's event thread at once (a
                    timer per reader, restarted per sample); with 10 ms a timer
                    already armed is left alone, which halved the context
                    switches of a 10-vehicle run (docs/dds_delivery.md). A NACK
                    for a sample sent less than 10 ms ago is ignored; the
                    reader repeats it on the next heartbeat (100 ms).
    plume_latched   reliable, transient-local: RunInfo, RunStatus, VehicleAnnounce,
                    for late joiners. The writer keeps its last sample and
                    heartbeats every 100 ms (Fast DDS's 3 s would repair a
                    lost end of run only after its writer left); the
                    reader keeps all until taken: of several announces matched
                    at once (vehicles, a scorer, any other peer) a reader's
                    KEEP_LAST 1 would lose all but the last of an instance
                    and the run would never start.
    plume_reliable_keyless, plume_latched_keyless
                    the same for ROS 2 mode, where every type is keyless (rmw's
                    types have no key): one instance per topic, so the latched
                    writer keeps 256 samples in it (one assignment per vehicle
                    of the largest swarm, with room), the reliable one 4096
                    as above, and the reader all.
  Every writer and reader holds its samples' payloads in DYNAMIC_REUSABLE
  memory: each payload the size of the sample it holds, reused once free.
  Fast DDS's default (PREALLOCATED_WITH_REALLOC) gives every payload the
  type's largest size, about 100 kB for a SensorReading whatever it holds,
  zeroed: while the scorer lagged the world's 4096-deep histories grew by
  that much per sample (a 3-vehicle world with the scorer stopped 3 s
  peaked at 301 MB, now 52 MB; README "Memory while the scorer lags (DDS)",
  scripts/dds_peak_rss.sh).
  Every profile raises the instance limit from Fast DDS's default of 10:
  every topic is keyed by vehicle (or run), so with the default an eleventh
  announcing vehicle (10 vehicles and the scorer) was silently refused by
  the world's reader and the run never started. 256 instances hold the
  largest swarm a scenario may hold (scenario.schema.json: 64 vehicles) with room
  for observers and foreign vehicles; max_samples covers 256 x the per-
  instance limit, as Fast DDS requires.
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
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1048576</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration>
      </times>
    </data_writer>
    <data_reader profile_name="plume_reliable">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>102400</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>400</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <data_writer profile_name="plume_latched">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="plume_latched">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>102400</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>400</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <data_writer profile_name="plume_reliable_keyless">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
        <nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration>
      </times>
    </data_writer>
    <data_reader profile_name="plume_reliable_keyless">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>102400</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>102400</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <data_writer profile_name="plume_latched_keyless">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>256</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_writer>
    <data_reader profile_name="plume_latched_keyless">
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>102400</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>102400</max_samples_per_instance>
          <allocated_samples>100</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>
  </profiles>
</dds>
