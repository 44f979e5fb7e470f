// The folders are layers: a file includes only its own folder's files and those of the
// folders below it, each by its path from the repository's root.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Bottom to top; the order the folders' CMake libraries link in. A folder's subfolders
// are layers of their own when listed (exact/fast sits on exact).
const std::vector<std::string> kLayers = {
    "common/system",
    "common",
    "chapter02_basic",
    "chapter02_basic/arithmetic",
    "chapter02_basic/parallel",
    "chapter02_basic/exact",
    "chapter02_basic/exact/fast",
    "chapter02_basic/variants",
    "chapter02_basic/diagrams",
    "chapter02_basic/square",
    "chapter02_basic/program",
    "chapter02_basic/main.cpp", // the binary: main() calls the program
};

// The layer of a file: the longest listed folder that holds it (or the file itself), or -1.
int LayerOf(const std::string& path) {
    int layer = -1;
    std::size_t longest = 0;
    for (std::size_t i = 0; i < kLayers.size(); ++i) {
        const std::string folder = kLayers[i] + "/";
        if ((path == kLayers[i] || path.compare(0, folder.size(), folder) == 0) &&
            folder.size() > longest)
            layer = static_cast<int>(i), longest = folder.size();
    }
    return layer;
}

struct Include {
    std::string file, target;
    int line;
};

std::vector<Include> ProjectIncludes() {
    const fs::path root = CGFS_SOURCE_DIR;
    const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
    std::vector<Include> includes;
    for (const char* top : {"common", "chapter02_basic"})
        for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".h" && ext != ".cpp")
                continue;
            std::ifstream in(entry.path());
            std::string text;
            for (int line = 1; std::getline(in, text); ++line)
                if (std::smatch m; std::regex_search(text, m, include_line))
                    includes.push_back(
                        {fs::relative(entry.path(), root).generic_string(), m[1].str(), line});
        }
    return includes;
}

} // namespace

TEST_CASE("layers: LayerOf places a file in its deepest listed folder") {
    CHECK(LayerOf("common/system/signals.h") == 0);
    CHECK(LayerOf("common/canvas.h") == 1);
    CHECK(LayerOf("chapter02_basic/render.h") == 2);
    CHECK(LayerOf("chapter02_basic/exact/rational.h") == 5);
    CHECK(LayerOf("chapter02_basic/exact/fast/lanes.h") == 6);
    CHECK(LayerOf("chapter02_basic/program/app.h") == 10);
    CHECK(LayerOf("chapter02_basic/main.cpp") == 11);
    CHECK(LayerOf("tests/test_layers.cpp") == -1);
}

TEST_CASE("layers: every include is rooted, and none points up") {
    const std::vector<Include> includes = ProjectIncludes();
    CHECK(includes.size() > 100);
    for (const Include& inc : includes) {
        CAPTURE(inc.file);
        CAPTURE(inc.line);
        CAPTURE(inc.target);
        // Rooted: the path from the repository's root, which names the file's folder.
        CHECK(fs::exists(fs::path(CGFS_SOURCE_DIR) / inc.target));
        const int from = LayerOf(inc.file), to = LayerOf(inc.target);
        REQUIRE(from >= 0);
        CHECK(to >= 0);
        CHECK(to <= from);
    }
}

TEST_CASE("layers: GMP is the exact folder's alone") {
    // Which files name GMP, directly or through the project's headers they include.
    const fs::path root = CGFS_SOURCE_DIR;
    std::vector<std::string> files;
    std::vector<std::vector<std::string>> targets;
    std::vector<bool> names_gmp;
    for (const char* top : {"common", "chapter02_basic"})
        for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".h" && ext != ".cpp")
                continue;
            files.push_back(fs::relative(entry.path(), root).generic_string());
            std::ifstream in(entry.path());
            const std::string text{std::istreambuf_iterator<char>(in), {}};
            names_gmp.push_back(text.find("<gmpxx.h>") != std::string::npos ||
                                text.find("<gmp.h>") != std::string::npos);
            targets.emplace_back();
            const std::regex include_line(R"re(#\s*include\s*"([^"]+)")re");
            for (auto it = std::sregex_iterator(text.begin(), text.end(), include_line);
                 it != std::sregex_iterator(); ++it)
                targets.back().push_back((*it)[1].str());
        }
    // Spread through the includes until nothing changes.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < files.size(); ++i)
            for (const std::string& target : targets[i]) {
                const auto at = std::find(files.begin(), files.end(), target);
                if (!names_gmp[i] && at != files.end() && names_gmp[at - files.begin()])
                    names_gmp[i] = changed = true;
            }
    }
    int in_exact = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        CAPTURE(files[i]);
        const bool exact = files[i].rfind("chapter02_basic/exact/", 0) == 0;
        in_exact += exact && names_gmp[i];
        if (!exact)
            CHECK_FALSE(names_gmp[i]);
    }
    CHECK(in_exact > 5); // rational.h, filter.h, ... and the files that use them
}

TEST_CASE("layers: only common/system calls the operating system") {
    // POSIX's headers, its calls that other headers may bring in unasked, and Linux's /proc:
    // where they appear, a port has work to do.
    const std::regex system_header(
        R"re(#\s*include\s*<(unistd\.h|fcntl\.h|spawn\.h|signal\.h|csignal|termios\.h|dirent\.h|sys/[a-z_]+\.h)>|"/proc/|\b(getpid|geteuid|getuid|isatty|fsync|sigaction|posix_spawn|dup2)\s*\(|\benviron\b)re");
    const fs::path root = CGFS_SOURCE_DIR;
    int in_system = 0;
    for (const char* top : {"common", "chapter02_basic", "bench"})
        for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".h" && ext != ".cpp")
                continue;
            const std::string file = fs::relative(entry.path(), root).generic_string();
            std::ifstream in(entry.path());
            const std::string text{std::istreambuf_iterator<char>(in), {}};
            const bool calls = std::regex_search(text, system_header);
            CAPTURE(file);
            if (file.rfind("common/system/", 0) == 0)
                in_system += calls;
            else
                CHECK_FALSE(calls);
        }
    CHECK(in_system >= 7); // each concern's .cpp
}
