// Learned agents as files: a checksummed binary table file (exact round trip) and a readable
// CSV export. Layout of format version 1, all little-endian, strings as u32 length + bytes:
//   magic "RLPRTAB\x1a" | u32 format version | u64 file size | str rlpr-lab version |
//   schema (names + max values, taskDims, structureDims, continuous names) | agent config |
//   i32 numActions | i32 episodes | block 1: u64 rows, descriptors, weights |
//   block 0: u64 exact observations, each with its visits, weights |
//   tiles: u64 touched rows, each u32 row, u64 visits, weights | u64 FNV-1a of all before.
#pragma once

#include <memory>
#include <string>

#include "rl/agent.h"
#include "rl/observation.h"

namespace rl {

/// Version of the binary table layout this build writes; it reads every version from 1 on
/// (version 1 has no agent.advantage and agent.structure_step: they read as off).
inline constexpr uint32_t kTableFormatVersion = 2;

/// Reads an agent from `path`. Fails (nullptr, `error` naming the file and what is wrong) on a
/// missing, foreign, truncated or corrupted file, a schema different from `expected` (saying
/// what differs) or, if `expectedVersion` is not empty, a file of another rlpr-lab version.
std::unique_ptr<Agent> loadAgent(const std::string& path, const Schema& expected,
                                 const std::string& expectedVersion, std::string& error);

/// The whole table file of `agent`, recording the rlpr-lab `version`. rl writes no files: the
/// application saves these bytes atomically (engine::writeFileAtomic).
std::string serializeAgent(const Agent& agent, const std::string& version);

/// loadAgent on bytes in memory; errors start with `source` instead of a path.
std::unique_ptr<Agent> parseAgent(const std::string& bytes, const std::string& source,
                                  const Schema& expected, const std::string& expectedVersion,
                                  std::string& error);

/// Empty if a and b are the same schema, else what differs first (e.g. "dimension 3 is named
/// 'c4', expected 'c3'").
std::string schemaDifference(const Schema& a, const Schema& expected);

/// A readable CSV of the table: one row per exact observation (its dimension values, q_<a>
/// per action, visits, greedy = lowest maximising action); tiles, acmac: one row per touched
/// tile ("tile", q_<a>, visits, greedy); grid: one row per visited cell (x_cell, y_cell,
/// theta_cell = floor of value / cell size, then q_<a>, visits, greedy).
std::string agentCsv(const Agent& agent);

}  // namespace rl
