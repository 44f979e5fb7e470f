// chapter02_basic: Figure 2-11 in a window, or any scene to a file (--help).
// The book's code is beside this file; the program around it is in program/.

#include "chapter02_basic/program/entry.h"

int main(int argc, char** argv) {
    return cgfs::Chapter02Main(argc, argv);
}
