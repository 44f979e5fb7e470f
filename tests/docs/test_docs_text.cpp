// The text a reader reads: no control characters in the pages, the README or the sources,
// and every reference of the form FILE.md, "SECTION" names a section that exists.

#include "tests/file_text.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = CGFS_SOURCE_DIR;

// The README, every page under docs/, and every source and script the repository keeps.
std::vector<fs::path> ReadersFiles() {
    std::vector<fs::path> files = {kRoot / "README.md"};
    for (const char* top : {"docs", "common", "chapter02_basic", "tests", "bench", ".ci"})
        for (const auto& entry : fs::recursive_directory_iterator(kRoot / top)) {
            const std::string ext = entry.path().extension().string();
            if (ext == ".md" || ext == ".h" || ext == ".cpp" || ext == ".sh" || ext == ".txt" ||
                ext == ".scene" || entry.path().filename() == "run")
                files.push_back(entry.path());
        }
    return files;
}

// Lines joined across a comment's or a quote's line breaks, and runs of spaces made one.
std::string Joined(const std::string& text) {
    return std::regex_replace(text, std::regex(R"(\s*\n\s*(//|>|#)?\s*)"), " ");
}

std::string WithoutBackticks(std::string s) {
    std::erase(s, '`');
    return s;
}

// Headings ("## Ranges") and a paragraph's run-in title ("**Comparing roots.** ...").
std::vector<std::string> SectionsOf(const std::string& page) {
    std::vector<std::string> sections;
    std::istringstream lines(page);
    const std::regex heading(R"(^#+\s+(.*\S)\s*$)"), run_in(R"(^\*\*?([^*]+?)[.:]?\*\*?)");
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, heading) || std::regex_search(line, m, run_in))
            sections.push_back(WithoutBackticks(m[1].str()));
    }
    return sections;
}

} // namespace

TEST_CASE("docs text: no control character but the newline") {
    const std::vector<fs::path> files = ReadersFiles();
    CHECK(files.size() > 100);
    for (const fs::path& file : files) {
        const std::string text = Slurp(file);
        int line = 1;
        for (const char c : text) {
            if (c == '\n')
                ++line;
            else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
                CAPTURE(file.string());
                CAPTURE(line);
                FAIL_CHECK("control character " << static_cast<int>(c));
            }
        }
    }
}

TEST_CASE("docs text: every FILE.md, \"SECTION\" reference names a section of that page") {
    const std::regex reference(R"re(([\w/.]*\w+\.md)`?, "([^"]+)")re");
    int references = 0;
    for (const fs::path& file : ReadersFiles()) {
        if (file.filename() == "test_docs_text.cpp")
            continue; // its own comments name the form
        const std::string text = Joined(Slurp(file));
        for (auto it = std::sregex_iterator(text.begin(), text.end(), reference);
             it != std::sregex_iterator(); ++it) {
            const std::string page = (*it)[1].str(), section = WithoutBackticks((*it)[2].str());
            CAPTURE(file.string());
            CAPTURE(page);
            CAPTURE(section);
            ++references;
            fs::path path;
            for (const fs::path& candidate :
                 {kRoot / page, kRoot / "docs" / page, file.parent_path() / page})
                if (fs::exists(candidate)) {
                    path = candidate;
                    break;
                }
            REQUIRE_MESSAGE(!path.empty(), "no such page");
            const std::vector<std::string> sections = SectionsOf(Slurp(path));
            CHECK_MESSAGE(std::find(sections.begin(), sections.end(), section) != sections.end(),
                          "no such section");
        }
    }
    CHECK(references > 20);
}

TEST_CASE("docs text: every ratio quoted outside the generated pages is one of theirs") {
    // accuracy.md, performance.md and square.md are written by the benchmarks in one run each;
    // a ratio such as 0.18x anywhere else must be one they print, so that it drifts with them.
    const std::string generated = Slurp(kRoot / "docs/accuracy.md") +
                                  Slurp(kRoot / "docs/performance.md") +
                                  Slurp(kRoot / "docs/square.md");
    const std::regex ratio(R"((^|[^\w.])(\d+\.\d+)x\b)");
    int quoted = 0;
    std::vector<fs::path> pages = {kRoot / "README.md"};
    for (const auto& entry : fs::directory_iterator(kRoot / "docs"))
        if (entry.path().extension() == ".md" && entry.path().filename() != "accuracy.md" &&
            entry.path().filename() != "performance.md" && entry.path().filename() != "square.md")
            pages.push_back(entry.path());
    for (const fs::path& page : pages) {
        const std::string text = Slurp(page);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), ratio);
             it != std::sregex_iterator(); ++it) {
            const std::string value = (*it)[2].str() + "x";
            CAPTURE(page.filename().string());
            CAPTURE(value);
            CHECK(std::regex_search(
                generated,
                std::regex("(^|[^\\w.])" + std::regex_replace(value, std::regex(R"(\.)"), R"(\.)") +
                           "\\b")));
            ++quoted;
        }
    }
    CHECK(quoted >= 3); // the README's 1.43x, 0.18x and 0.09x at least
    // The README's wrong-pixel counts are the accuracy page's.
    const std::string readme = Slurp(kRoot / "README.md");
    std::smatch m;
    REQUIRE(std::regex_search(readme, m, std::regex(R"(gets up to (\d+) of\s+(\d+)\s+pixels)")));
    CHECK(generated.find("double/book's " + m[1].str()) != std::string::npos);
    CHECK(generated.find(m[2].str()) != std::string::npos);
    REQUIRE(std::regex_search(readme, m, std::regex(R"(the stable one at most (\d+))")));
    CHECK(generated.find("at most " + m[1].str() + " pixels") != std::string::npos);
}
