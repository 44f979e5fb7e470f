#pragma once
// The standard error stream: whether a person watches it, and keeping a library quiet on it.

#include <functional>

namespace cgfs {

bool StderrIsTerminal();

// Runs `call` with stderr sent nowhere, for libraries that print while probing what is not
// there; the caller reads their own error report instead.
int WithStderrSilenced(const std::function<int()>& call);

} // namespace cgfs
