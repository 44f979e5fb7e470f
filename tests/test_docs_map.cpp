// docs/chapter02.md, the equation-to-code map, cannot go stale: every cited
// line range still starts at the code it names and ends where that code ends,
// every label and listing has an entry, every cited test and file exists, and
// the probe output it quotes is what the probe prints now.

#include "app.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Lines = std::vector<std::string>;
// A file of the repository by its relative path, or nothing when it does not exist.
using ReadFn = std::function<std::optional<Lines>(const std::string&)>;

Lines SplitLines(const std::string& text) {
    Lines lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

std::optional<Lines> ReadSourceFile(const std::string& relative) {
    const fs::path path = fs::path(CGFS_SOURCE_DIR) / relative;
    if (!fs::is_regular_file(path))
        return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return SplitLines(s.str());
}

// A line's code without its // comment and without the insides of its literals.
std::string CodeOf(const std::string& line) {
    std::string code;
    char quote = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (quote) {
            if (ch == '\\')
                ++i;
            else if (ch == quote)
                quote = 0;
            continue;
        }
        if (ch == '/' && i + 1 < line.size() && line[i + 1] == '/')
            break;
        if (ch == '"' || ch == '\'')
            quote = ch;
        code += ch;
    }
    const std::size_t end = code.find_last_not_of(" \t\r");
    return end == std::string::npos ? "" : code.substr(0, end + 1);
}

bool Blank(const std::string& line) {
    return line.find_first_not_of(" \t\r") == std::string::npos;
}

// The lines (1-based) where a citation starting at `first` may end: each one that
// closes a statement or block at the starting depth, within the paragraph that
// begins at `first` (up to a blank line or the enclosing block's closing brace).
std::vector<int> ConstructEnds(const Lines& lines, int first) {
    std::vector<int> ends;
    int depth = 0;
    for (int n = first; n <= static_cast<int>(lines.size()); ++n) {
        const std::string& line = lines[static_cast<std::size_t>(n - 1)];
        if (n > first && depth == 0 && Blank(line))
            break;
        const std::string code = CodeOf(line);
        bool closes_enclosing = false;
        for (char ch : code) {
            depth += ch == '{' ? 1 : ch == '}' ? -1 : 0;
            closes_enclosing = closes_enclosing || depth < 0;
        }
        if (closes_enclosing)
            break;
        if (depth == 0 && !code.empty() && (code.back() == ';' || code.back() == '}'))
            ends.push_back(n);
    }
    return ends;
}

struct Heading {
    int line; // 1-based in the doc
    std::string text;
};

// The labels that must each have an entry: a heading that starts with the label.
std::vector<std::string> RequiredLabels() {
    std::vector<std::string> labels;
    // Appended, not "E" + string: GCC 12 warns falsely (-Wrestrict) on the latter.
    for (int e = 1; e <= 13; ++e)
        labels.push_back(std::string("E").append(std::to_string(e)));
    for (int l = 1; l <= 5; ++l)
        labels.push_back(std::string("Listing 2-").append(std::to_string(l)));
    labels.push_back("Table 2-1");
    return labels;
}

bool HeadingIsFor(const std::string& heading, const std::string& label) {
    if (heading.rfind(label, 0) != 0)
        return false;
    // "E1" is not "E10": the label ends where the heading's digits do.
    return heading.size() == label.size() ||
           !std::isdigit(static_cast<unsigned char>(heading[label.size()]));
}

// Every problem with the map `doc` (docs/chapter02.md's lines), one message each.
std::vector<std::string> CheckMap(const Lines& doc, const ReadFn& read) {
    std::vector<std::string> errors;
    auto error = [&](int doc_line, const std::string& what) {
        errors.push_back("docs/chapter02.md:" + std::to_string(doc_line) + ": " + what);
    };

    const std::regex heading_re(R"(^#{1,6} (.*)$)");
    const std::regex code_re(R"(\[([^\]]*)\]\(\.\./([^)#\s]+)#L(\d+)(?:-L(\d+))?\))");
    const std::regex test_re(R"re(\[`TEST_CASE\("([^"]+)"\)`\]\(\.\./([^)#\s]+)#L(\d+)\))re");
    const std::regex link_re(R"(\]\(([^)#\s]+)(#[^)\s]*)?\))");

    std::vector<Heading> headings;
    // Per doc line: how many code and test citations it holds.
    std::vector<int> code_at(doc.size() + 1, 0), tests_at(doc.size() + 1, 0);

    for (int n = 1; n <= static_cast<int>(doc.size()); ++n) {
        const std::string& line = doc[static_cast<std::size_t>(n - 1)];
        std::smatch m;
        if (std::regex_match(line, m, heading_re))
            headings.push_back({n, m[1]});

        for (auto it = std::sregex_iterator(line.begin(), line.end(), link_re);
             it != std::sregex_iterator(); ++it) {
            const std::string target = (*it)[1];
            if (target.rfind("http", 0) == 0 || target.rfind("mailto:", 0) == 0)
                continue;
            const std::string relative = (fs::path("docs") / target).lexically_normal().string();
            if (!read(relative))
                error(n, "links to " + relative + ", which does not exist");
        }

        for (auto it = std::sregex_iterator(line.begin(), line.end(), test_re);
             it != std::sregex_iterator(); ++it) {
            const std::smatch& t = *it;
            ++tests_at[static_cast<std::size_t>(n)];
            const std::string name = t[1], path = t[2];
            const int at = std::stoi(t[3]);
            const std::string wanted = "TEST_CASE(\"" + name + "\")";
            const std::optional<Lines> file = read(path);
            if (!file)
                continue; // reported as a missing link above
            if (at < 1 || at > static_cast<int>(file->size()) ||
                (*file)[static_cast<std::size_t>(at - 1)].find(wanted) == std::string::npos) {
                std::string where = "no such test in " + path;
                for (std::size_t k = 0; k < file->size(); ++k)
                    if ((*file)[k].find(wanted) != std::string::npos)
                        where = "it is at " + path + "#L" + std::to_string(k + 1);
                error(n, "cites " + wanted + " at " + path + "#L" + std::to_string(at) + ", but " +
                             where);
            }
        }

        for (auto it = std::sregex_iterator(line.begin(), line.end(), code_re);
             it != std::sregex_iterator(); ++it) {
            const std::smatch& c = *it;
            const std::string text = c[1], path = c[2];
            if (path.rfind("tests/", 0) == 0 && text.rfind("`TEST_CASE(", 0) == 0)
                continue; // a test citation, checked above
            ++code_at[static_cast<std::size_t>(n)];
            const int first = std::stoi(c[3]);
            const int last = c[4].matched ? std::stoi(c[4]) : first;
            const std::string range = path + "#L" + std::to_string(first) +
                                      (c[4].matched ? "-L" + std::to_string(last) : "");
            if (text != range)
                error(n, "link text '" + text + "' does not name its target " + range);
            // The anchor: the code span right after the link.
            const std::string rest =
                line.substr(static_cast<std::size_t>(c.position(0) + c.length(0)));
            std::smatch a;
            if (!std::regex_search(rest, a, std::regex(R"(^\s*`([^`]+)`)"))) {
                error(n,
                      range + " names no symbol or marker: write it in `backticks` after the link");
                continue;
            }
            const std::string anchor = a[1];
            const std::optional<Lines> file = read(path);
            if (!file)
                continue; // reported as a missing link above
            if (first < 1 || last < first || last > static_cast<int>(file->size())) {
                error(n, range + " is not a range of lines of " + path);
                continue;
            }
            if ((*file)[static_cast<std::size_t>(first - 1)].find(anchor) == std::string::npos) {
                std::string where = "it is on no line of " + path;
                for (std::size_t k = 0; k < file->size(); ++k)
                    if ((*file)[k].find(anchor) != std::string::npos) {
                        where = "it is now on line " + std::to_string(k + 1);
                        break;
                    }
                error(n, range + " does not start at `" + anchor + "`: " + where);
                continue;
            }
            const std::vector<int> ends = ConstructEnds(*file, first);
            if (std::find(ends.begin(), ends.end(), last) == ends.end()) {
                std::string valid;
                for (int e : ends)
                    valid += (valid.empty() ? "" : ", ") + std::to_string(e);
                error(n, range + " (`" + anchor +
                             "`) does not end where its code ends; it may end at line " +
                             (valid.empty() ? std::string("none") : valid));
            }
        }
    }

    for (const std::string& label : RequiredLabels()) {
        std::vector<std::size_t> found;
        for (std::size_t h = 0; h < headings.size(); ++h)
            if (HeadingIsFor(headings[h].text, label))
                found.push_back(h);
        if (found.size() != 1) {
            error(found.empty() ? 1 : headings[found[1]].line,
                  found.empty() ? "no entry for " + label : "more than one entry for " + label);
            continue;
        }
        const std::size_t h = found[0];
        const int begin = headings[h].line;
        const int end =
            h + 1 < headings.size() ? headings[h + 1].line : static_cast<int>(doc.size()) + 1;
        int code = 0, tests = 0;
        bool math = false;
        for (int n = begin; n < end; ++n) {
            code += code_at[static_cast<std::size_t>(n)];
            tests += tests_at[static_cast<std::size_t>(n)];
            math = math || doc[static_cast<std::size_t>(n - 1)].find('$') != std::string::npos ||
                   doc[static_cast<std::size_t>(n - 1)].rfind("```", 0) == 0;
        }
        if (code == 0)
            error(begin, label + " cites no code");
        if (tests == 0)
            error(begin, label + " cites no test");
        if (!math)
            error(begin, label + " does not show the book's form");
    }
    return errors;
}

std::string Joined(const std::vector<std::string>& errors) {
    std::string s;
    for (const std::string& e : errors)
        s += e + "\n";
    return s;
}

// An in-memory repository for testing the checker itself.
ReadFn Files(std::map<std::string, std::string> files) {
    return [files = std::move(files)](const std::string& path) -> std::optional<Lines> {
        const auto it = files.find(path);
        if (it == files.end())
            return std::nullopt;
        return SplitLines(it->second);
    };
}

const char* const kListing = R"(#pragma once

// Listing 9-9: a sum.
template <typename T>
T Sum(T a, T b) {
    T s = a + b;

    return s;
}

int Twice(int x) { return 2 * x; }
)";

const char* const kTests = R"(TEST_CASE("Sum") {
}
)";

// A complete map over kListing: every label, each with math, code and a test.
std::string GoodMap() {
    std::string doc = "# A map\n\n";
    for (const std::string& label : RequiredLabels())
        doc += "### " + label +
               ": something\n\n$x$\n\n"
               "[src/sum.h#L3-L9](../src/sum.h#L3-L9) `// Listing 9-9`, "
               "[src/sum.h#L11](../src/sum.h#L11) `Twice`, "
               "[`TEST_CASE(\"Sum\")`](../tests/test_sum.cpp#L1)\n\n";
    return doc;
}

std::vector<std::string> Check(const std::string& doc, const std::string& listing = kListing) {
    return CheckMap(SplitLines(doc),
                    Files({{"src/sum.h", listing}, {"tests/test_sum.cpp", kTests}}));
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("docs map: the checker finds each kind of staleness") {
    REQUIRE(Check(GoodMap()).empty());
    SUBCASE("code moved down by one line") {
        const auto errors =
            Check(GoodMap(), Replace(kListing, "#pragma once\n", "#pragma once\n\n"));
        REQUIRE(!errors.empty());
        CHECK(Joined(errors).find(
                  "src/sum.h#L3-L9 does not start at `// Listing 9-9`: it is now on line 4") !=
              std::string::npos);
    }
    SUBCASE("a range that stops inside the body, or runs past it") {
        for (const char* range : {"L3-L6", "L3-L11"}) {
            const std::string doc =
                Replace(GoodMap(), "[src/sum.h#L3-L9](../src/sum.h#L3-L9)",
                        std::string("[src/sum.h#") + range + "](../src/sum.h#" + range + ")");
            const auto errors = Check(doc);
            CHECK(Joined(errors).find("does not end where its code ends; it may end at line 9") !=
                  std::string::npos);
        }
    }
    SUBCASE("a body that grew by a line") {
        const auto errors = Check(
            GoodMap(), Replace(kListing, "    T s = a + b;\n", "    T s = a + b;\n    s += 0;\n"));
        CHECK(Joined(errors).find("it may end at line 10") != std::string::npos);
    }
    SUBCASE("a citation without its symbol, or with a link text that lies") {
        CHECK(Joined(Check(Replace(GoodMap(), " `Twice`", ""))).find("names no symbol or marker") !=
              std::string::npos);
        CHECK(Joined(Check(Replace(GoodMap(), "[src/sum.h#L11]", "[src/sum.h#L12]")))
                  .find("does not name its target src/sum.h#L11") != std::string::npos);
    }
    SUBCASE("a label without an entry, or with one that cites nothing") {
        CHECK(Joined(Check(Replace(GoodMap(), "### E7: something", "### E77: something")))
                  .find("no entry for E7") != std::string::npos);
        CHECK(Joined(Check(Replace(GoodMap(), "### Table 2-1: something", "### Table 2-2")))
                  .find("no entry for Table 2-1") != std::string::npos);
        const std::string bare = GoodMap() + "### Listing 2-5 again\n";
        CHECK(Joined(Check(Replace(bare, "### Listing 2-5:", "### Listing 2-55:")))
                  .find("Listing 2-5 cites no code") != std::string::npos);
    }
    SUBCASE("a test or a file that does not exist") {
        CHECK(Joined(Check(Replace(GoodMap(), "TEST_CASE(\"Sum\")", "TEST_CASE(\"Product\")")))
                  .find("no such test in tests/test_sum.cpp") != std::string::npos);
        const std::string doc = Replace(GoodMap(), "(../src/sum.h#L11)", "(../src/gone.h#L11)");
        CHECK(Joined(Check(Replace(doc, "[src/sum.h#L11]", "[src/gone.h#L11]")))
                  .find("links to src/gone.h, which does not exist") != std::string::npos);
        CHECK(Joined(Check(GoodMap() + "See [the study](accuracy-gone.md).\n"))
                  .find("links to docs/accuracy-gone.md, which does not exist") !=
              std::string::npos);
    }
}

TEST_CASE("docs map: docs/chapter02.md is current") {
    const std::optional<Lines> doc = ReadSourceFile("docs/chapter02.md");
    REQUIRE_MESSAGE(doc, "docs/chapter02.md is missing");
    const std::vector<std::string> errors = CheckMap(*doc, ReadSourceFile);
    CHECK_MESSAGE(errors.empty(), Joined(errors));
}

TEST_CASE("docs map: the probe output docs/chapter02.md quotes is what --probe prints") {
    // Each "<!-- chapter02_basic ARGS -->" line is followed by a ``` block of its output.
    const std::optional<Lines> doc = ReadSourceFile("docs/chapter02.md");
    REQUIRE(doc);
    const std::regex run_re(R"(^<!-- chapter02_basic (.*) -->$)");
    int quoted = 0;
    for (std::size_t n = 0; n < doc->size(); ++n) {
        std::smatch m;
        if (!std::regex_match((*doc)[n], m, run_re))
            continue;
        ++quoted;
        std::vector<std::string> args;
        std::istringstream words(m[1].str());
        for (std::string w; words >> w;)
            args.push_back(w);
        REQUIRE(n + 1 < doc->size());
        REQUIRE((*doc)[n + 1].rfind("```", 0) == 0);
        std::string quoted_text;
        std::size_t k = n + 2;
        for (; k < doc->size() && (*doc)[k].rfind("```", 0) != 0; ++k)
            quoted_text += (*doc)[k] + "\n";
        std::ostringstream out, err;
        const int status = cgfs::RunChapter02(args, out, err,
                                              [](const cgfs::Scene&, const cgfs::Options&,
                                                 const cgfs::Canvas&, double) { return 99; });
        CHECK_MESSAGE(status == 0, m[1].str() << ": " << err.str());
        CHECK_MESSAGE(out.str() == quoted_text,
                      "docs/chapter02.md:" << n + 1 << ": chapter02_basic " << m[1].str()
                                           << " now prints\n"
                                           << out.str());
        n = k;
    }
    CHECK(quoted >= 1);
}
