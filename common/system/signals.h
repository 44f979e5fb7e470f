#pragma once
// Quitting on a signal: SIGINT, SIGTERM and SIGHUP end the process at once, with the
// shell's status 128 + signal, after `cleanup` (which must be async-signal-safe).

namespace cgfs {

// Also makes a file-size limit fail a write (EFBIG), reported as any write error,
// instead of killing the process.
void QuitOnSignals(void (*cleanup)() noexcept);

} // namespace cgfs
