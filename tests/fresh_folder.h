#pragma once
// An empty folder of the test's own under the system's temporary folder.

#include <filesystem>
#include <string>
#include <unistd.h>

inline std::filesystem::path FreshFolder(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("cgfs-test-" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}
