#pragma once
// What a sharded `satsim sweep` (or `bench paper`) prints for when every shard is done: a
// command that works whether the shards share one folder or each has its own.

#include <filesystem>
#include <string>

#include "runner/sweep/plan.h"

namespace satsim::runner {

// The folders to name after `command` ("satsim merge"), for shard `shard` that wrote into
// `out`. When the folder's name holds the shard index (out/s43_1 for shard 1/3), the other
// shards' folders are taken to differ only there, and all are named (out/s43_0 out/s43_1
// out/s43_2; beyond 8 shards a shell glob, out/s43_*); otherwise the shards share `out`.
std::string merge_hint(const std::string& command, const std::filesystem::path& out, const Shard& shard);

}  // namespace satsim::runner
