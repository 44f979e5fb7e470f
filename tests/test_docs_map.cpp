// docs/chapter02.md, the equation-to-code map, cannot go stale: every cited
// line range still starts at the code it names and ends where that code ends,
// every label and listing has an entry, every cited test and file exists, and
// the probe output it quotes is what the probe prints now.

#include "program/app.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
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

// A Markdown link [text](target#fragment) on one line, and where it ends.
struct Link {
    std::string text, target, fragment;
    std::size_t end;
};

std::vector<Link> LinksOf(const std::string& line) {
    std::vector<Link> links;
    for (std::size_t from = 0;;) {
        const std::size_t mid = line.find("](", from);
        if (mid == std::string::npos)
            return links;
        const std::size_t open = line.rfind('[', mid), close = line.find(')', mid + 2);
        if (open == std::string::npos || close == std::string::npos) {
            from = mid + 2;
            continue;
        }
        const std::string destination = line.substr(mid + 2, close - mid - 2);
        const std::size_t hash = destination.find('#');
        links.push_back({line.substr(open + 1, mid - open - 1), destination.substr(0, hash),
                         hash == std::string::npos ? "" : destination.substr(hash), close + 1});
        from = close + 1;
    }
}

// "#L12" or "#L12-L14" as (12, 12) or (12, 14); nothing for any other fragment.
std::optional<std::pair<int, int>> LineRange(const std::string& fragment) {
    auto number = [&](std::size_t& at) -> std::optional<int> {
        if (at + 1 >= fragment.size() || fragment[at] != 'L' ||
            !std::isdigit(static_cast<unsigned char>(fragment[at + 1])))
            return std::nullopt;
        int n = 0;
        for (++at; at < fragment.size() && std::isdigit(static_cast<unsigned char>(fragment[at])) &&
                   n < 1000000;
             ++at)
            n = n * 10 + (fragment[at] - '0');
        return n;
    };
    std::size_t at = 1;
    if (fragment.empty() || fragment[0] != '#')
        return std::nullopt;
    const std::optional<int> first = number(at);
    if (!first)
        return std::nullopt;
    if (at == fragment.size())
        return std::pair{*first, *first};
    if (fragment[at] != '-')
        return std::nullopt;
    ++at;
    const std::optional<int> last = number(at);
    if (!last || at != fragment.size())
        return std::nullopt;
    return std::pair{*first, *last};
}

// The first `code span` after position `at`, when only spaces come before it.
std::optional<std::string> CodeSpanAfter(const std::string& line, std::size_t at) {
    at = line.find_first_not_of(' ', at);
    if (at == std::string::npos || line[at] != '`')
        return std::nullopt;
    const std::size_t close = line.find('`', at + 1);
    if (close == std::string::npos || close == at + 1)
        return std::nullopt;
    return line.substr(at + 1, close - at - 1);
}

// Every problem with the map `doc` (docs/chapter02.md's lines), one message each.
std::vector<std::string> CheckMap(const Lines& doc, const ReadFn& read) {
    std::vector<std::string> errors;
    auto error = [&](int doc_line, const std::string& what) {
        errors.push_back("docs/chapter02.md:" + std::to_string(doc_line) + ": " + what);
    };
    const std::string test_open = "`TEST_CASE(\"", test_close = "\")`";

    std::vector<Heading> headings;
    // Per doc line: how many code and test citations it holds.
    std::vector<int> code_at(doc.size() + 1, 0), tests_at(doc.size() + 1, 0);

    for (int n = 1; n <= static_cast<int>(doc.size()); ++n) {
        const std::string& line = doc[static_cast<std::size_t>(n - 1)];
        const std::size_t hashes = line.find_first_not_of('#');
        if (hashes >= 1 && hashes <= 6 && hashes != std::string::npos && line[hashes] == ' ')
            headings.push_back({n, line.substr(hashes + 1)});

        for (const Link& link : LinksOf(line)) {
            if (link.target.empty() || link.target.rfind("http", 0) == 0 ||
                link.target.rfind("mailto:", 0) == 0)
                continue; // within this page, or outside the repository
            const std::string path =
                (fs::path("docs") / link.target).lexically_normal().generic_string();
            const std::optional<Lines> file = read(path);
            if (!file) {
                error(n, "links to " + path + ", which does not exist");
                continue;
            }
            const std::optional<std::pair<int, int>> lines = LineRange(link.fragment);
            if (!lines)
                continue; // a whole file
            const auto [first, last] = *lines;
            const std::string range = path + link.fragment;

            if (link.text.size() > test_open.size() + test_close.size() &&
                link.text.rfind(test_open, 0) == 0 &&
                link.text.compare(link.text.size() - test_close.size(), test_close.size(),
                                  test_close) == 0) {
                ++tests_at[static_cast<std::size_t>(n)];
                const std::string wanted = link.text.substr(1, link.text.size() - 2);
                if (first != last || first < 1 || first > static_cast<int>(file->size()) ||
                    (*file)[static_cast<std::size_t>(first - 1)].find(wanted) ==
                        std::string::npos) {
                    std::string where = "no such test in " + path;
                    for (std::size_t k = 0; k < file->size(); ++k)
                        if ((*file)[k].find(wanted) != std::string::npos)
                            where = "it is at " + path + "#L" + std::to_string(k + 1);
                    error(n, "cites " + wanted + " at " + range + ", but " + where);
                }
                continue;
            }

            ++code_at[static_cast<std::size_t>(n)];
            if (link.text != range)
                error(n, "link text '" + link.text + "' does not name its target " + range);
            const std::optional<std::string> anchor = CodeSpanAfter(line, link.end);
            if (!anchor) {
                error(n,
                      range + " names no symbol or marker: write it in `backticks` after the link");
                continue;
            }
            if (first < 1 || last < first || last > static_cast<int>(file->size())) {
                error(n, range + " is not a range of lines of " + path);
                continue;
            }
            if ((*file)[static_cast<std::size_t>(first - 1)].find(*anchor) == std::string::npos) {
                std::string where = "it is on no line of " + path;
                for (std::size_t k = 0; k < file->size(); ++k)
                    if ((*file)[k].find(*anchor) != std::string::npos) {
                        where = "it is now on line " + std::to_string(k + 1);
                        break;
                    }
                error(n, range + " does not start at `" + *anchor + "`: " + where);
                continue;
            }
            const std::vector<int> ends = ConstructEnds(*file, first);
            if (std::find(ends.begin(), ends.end(), last) == ends.end()) {
                std::string valid;
                for (int e : ends)
                    valid += (valid.empty() ? "" : ", ") + std::to_string(e);
                error(n, range + " (`" + *anchor +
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
    const std::string open = "<!-- chapter02_basic ", close = " -->";
    int quoted = 0;
    for (std::size_t n = 0; n < doc->size(); ++n) {
        const std::string& line = (*doc)[n];
        if (line.size() <= open.size() + close.size() || line.rfind(open, 0) != 0 ||
            line.compare(line.size() - close.size(), close.size(), close) != 0)
            continue;
        ++quoted;
        const std::string command =
            line.substr(open.size(), line.size() - open.size() - close.size());
        std::vector<std::string> args;
        std::istringstream words(command);
        for (std::string w; words >> w;)
            args.push_back(w);
        REQUIRE(n + 1 < doc->size());
        REQUIRE((*doc)[n + 1].rfind("```", 0) == 0);
        std::string quoted_text;
        std::size_t k = n + 2;
        for (; k < doc->size() && (*doc)[k].rfind("```", 0) != 0; ++k)
            quoted_text += (*doc)[k] + "\n";
        std::ostringstream out, err;
        const int status = cgfs::RunChapter02(
            args, out, err, [](const cgfs::Scene&, const cgfs::Options&) { return 99; });
        CHECK_MESSAGE(status == 0, command << ": " << err.str());
        CHECK_MESSAGE(out.str() == quoted_text, "docs/chapter02.md:" << n + 1
                                                                     << ": chapter02_basic "
                                                                     << command << " now prints\n"
                                                                     << out.str());
        n = k;
    }
    CHECK(quoted >= 1);
}
