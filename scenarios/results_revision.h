#pragma once
// The results revision: which code made a batch's runs. A build whose runs
// differ from an older build's for the same scenario and seed (new random
// streams, physics, behaviors, scoring) has a higher revision, and the
// revision is part of every scenario digest (scenario_digest.h), so a results
// folder, shard or sweep point made by another revision is refused on
// resume or merge instead of silently mixing two kinds of runs. The test
// ResultsRevision.PinnedRunsAreTheOnesThisRevisionMakes pins what this
// revision's runs are; a change that fails it bumps the revision.
//
// 1: up to commit 4e1b647 (the filaments' noise from one generator).
// 2: from 4e1b647 (four generator lanes, 256-layer ziggurat).
// 3: the filaments' noise by the Box-Muller transform in single precision,
//    each coordinate's draws in a block of their own.
// 4: swarm avoidance with encounter memory (vehicles/encounter_memory.h):
//    a pass side kept per encounter, threats weighted by their depth.
// 5: scoring: a declarator that had not declared when a cooperative
//    declaration ended its vehicle's search is `search_ended`, no longer
//    `over_time` (runs of cooperation.declaration_ends_search only).
// 6: swarm avoidance: an encounter's agreed pass side is given up for the
//    predicted one once the closest approach lies kSideSwitchM (0.5 m) on
//    the other side (vehicles/avoidance.h); every run with an encounter.

namespace plume::scenarios {

inline constexpr int kResultsRevision = 6;

}  // namespace plume::scenarios
