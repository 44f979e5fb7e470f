#pragma once
// A whole file's bytes, for tests that compare what was written.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

inline std::string Slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
