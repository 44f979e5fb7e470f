#pragma once
// Running another program, as the benchmark times whole commands.

#include <string>
#include <vector>

namespace cgfs {

// Runs `program` with `args`, its output discarded, and waits for it: its exit status, or
// -1 if it ended otherwise. Throws std::runtime_error if it cannot start.
int RunQuietly(const std::string& program, const std::vector<std::string>& args);

} // namespace cgfs
