#pragma once
// An empty folder of the test's own under the system's temporary folder, removed at exit.

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

// cgfs-test-<pid>, the process's root for every FreshFolder: removed, tree and all, at exit.
inline const std::filesystem::path& FreshFolderRoot() {
    struct Root {
        std::filesystem::path path =
            std::filesystem::temp_directory_path() / ("cgfs-test-" + std::to_string(::getpid()));
        ~Root() {
            std::error_code ignored; // a destructor must not throw; a leftover is all it risks
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Root root;
    return root.path;
}

inline std::filesystem::path FreshFolder(const std::string& name) {
    const std::filesystem::path dir = FreshFolderRoot() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}
