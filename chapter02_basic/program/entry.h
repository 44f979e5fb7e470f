#pragma once
// The program's entry point: main() in chapter02_basic/main.cpp only calls it.

namespace cgfs {

// Parses the command line, renders, then opens the window or writes the file;
// returns the exit status (0, 1 a failure to write or display, 2 bad input).
int Chapter02Main(int argc, char** argv);

} // namespace cgfs
