// docs/chapter02.md, the walk through the chapter, cannot go stale: every C++
// block is, byte for byte, the source lines its link names; every label and
// listing has an entry with the book's form, code and a test; every cited test,
// file and picture exists; and the probe output it quotes is what --probe prints.

#include "chapter02_basic/program/app.h"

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

// "### E1: ..." is for E1, not for E10; a heading may name several labels, "E1, E2, E3: ...".
bool HeadingIsFor(const std::string& heading, const std::string& label) {
    for (std::size_t at = heading.find(label); at != std::string::npos;
         at = heading.find(label, at + 1)) {
        const std::size_t end = at + label.size();
        const bool starts = at == 0 || heading[at - 1] == ' ' || heading[at - 1] == ',';
        const bool ends =
            end == heading.size() || !std::isdigit(static_cast<unsigned char>(heading[end]));
        if (starts && ends)
            return true;
    }
    return false;
}

// A Markdown link [text](target#fragment) on one line; images ![alt](...) too.
struct Link {
    std::string text, target, fragment;
    bool image;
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
                         hash == std::string::npos ? "" : destination.substr(hash),
                         open > 0 && line[open - 1] == '!'});
        from = close + 1;
    }
}

// "#L12" or "#L12-L14" as (12, 12) or (12, 14); nothing for any other fragment.
std::optional<std::pair<int, int>> LineRange(const std::string& fragment) {
    int first = 0, last = 0;
    char extra = 0;
    if (std::sscanf(fragment.c_str(), "#L%d-L%d%c", &first, &last, &extra) == 2 && first >= 1)
        return std::pair{first, last};
    if (std::sscanf(fragment.c_str(), "#L%d%c", &first, &extra) == 1 && first >= 1)
        return std::pair{first, first};
    return std::nullopt;
}

bool IsRepositoryLink(const Link& link) {
    return !link.target.empty() && link.target.rfind("http", 0) != 0 &&
           link.target.rfind("mailto:", 0) != 0;
}

// Every problem with the walk `doc` (docs/chapter02.md's lines), one message each.
std::vector<std::string> CheckWalk(const Lines& doc, const ReadFn& read) {
    std::vector<std::string> errors;
    auto error = [&](std::size_t doc_line, const std::string& what) {
        errors.push_back("docs/chapter02.md:" + std::to_string(doc_line) + ": " + what);
    };
    const std::string test_open = "`TEST_CASE(\"", test_close = "\")`";
    struct Heading {
        std::size_t line;
        std::string text;
    };
    std::vector<Heading> headings;
    // Per doc line (1-based): a checked C++ block starts here, a test is cited here.
    std::vector<bool> code_at(doc.size() + 2, false), test_at(doc.size() + 2, false),
        math_at(doc.size() + 2, false);
    int pictures = 0;
    std::optional<std::string> cited_range; // the last source range linked, for the next block

    for (std::size_t n = 1; n <= doc.size(); ++n) {
        const std::string& line = doc[n - 1];
        for (char ch : line)
            if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t') || ch == 0x7F)
                error(n, "holds a control byte (" + std::to_string(static_cast<int>(ch)) + ")");
        if (line.rfind("```", 0) == 0) {
            const std::string kind = line.substr(3);
            std::size_t end = n + 1;
            while (end <= doc.size() && doc[end - 1].rfind("```", 0) != 0)
                ++end;
            if (end > doc.size()) {
                error(n, "a ``` block that never closes");
                break;
            }
            math_at[n] = kind == "text";
            if (kind == "cpp") {
                code_at[n] = true;
                if (!cited_range) {
                    error(n, "a ```cpp block without a link to the lines it quotes just before it");
                } else {
                    const std::size_t hash = cited_range->find('#');
                    const std::string path = cited_range->substr(0, hash);
                    const auto range = LineRange(cited_range->substr(hash));
                    const std::optional<Lines> file = read(path);
                    const Lines block(doc.begin() + static_cast<long>(n),
                                      doc.begin() + static_cast<long>(end - 1));
                    if (!file || !range || range->second > static_cast<int>(file->size()))
                        error(n, *cited_range + " is not a range of lines of an existing file");
                    else if (!std::equal(block.begin(), block.end(),
                                         file->begin() + range->first - 1,
                                         file->begin() + range->second))
                        error(
                            n, "the ```cpp block is not " + *cited_range +
                                   " byte for byte; those lines now read:\n" + [&] {
                                       std::string s;
                                       for (int k = range->first; k <= range->second; ++k)
                                           s += (*file)[static_cast<std::size_t>(k - 1)] + "\n";
                                       return s;
                                   }());
                }
            }
            cited_range.reset();
            n = end;
            continue;
        }
        if (line.rfind("    ", 0) == 0 && !line.empty() &&
            line.find_first_not_of(' ') != std::string::npos && n > 1 && doc[n - 2].empty())
            error(n, "an indented code block; write a fenced ```cpp or ```text block");
        const std::size_t hashes = line.find_first_not_of('#');
        if (hashes >= 1 && hashes <= 6 && hashes != std::string::npos && line[hashes] == ' ')
            headings.push_back({n, line.substr(hashes + 1)});
        math_at[n] = line.find('$') != std::string::npos;
        if (!line.empty() && line.find_first_not_of(' ') != std::string::npos)
            cited_range.reset();
        for (const Link& link : LinksOf(line)) {
            if (!IsRepositoryLink(link))
                continue;
            const std::string path =
                (fs::path("docs") / link.target).lexically_normal().generic_string();
            const std::optional<Lines> file = read(path);
            if (!file) {
                error(n, "links to " + path + ", which does not exist");
                continue;
            }
            pictures += link.image;
            const auto range = LineRange(link.fragment);
            if (!range)
                continue;
            if (range->second < range->first || range->second > static_cast<int>(file->size())) {
                error(n, path + link.fragment + " is not a range of lines of " + path);
                continue;
            }
            if (link.text.size() > test_open.size() + test_close.size() &&
                link.text.rfind(test_open, 0) == 0) {
                test_at[n] = true;
                const std::string wanted = link.text.substr(1, link.text.size() - 2);
                if ((*file)[static_cast<std::size_t>(range->first - 1)].find(wanted) ==
                    std::string::npos) {
                    std::string where = "no such test in " + path;
                    for (std::size_t k = 0; k < file->size(); ++k)
                        if ((*file)[k].find(wanted) != std::string::npos)
                            where = "it is at " + path + "#L" + std::to_string(k + 1);
                    error(n, "cites " + wanted + " at " + path + link.fragment + ", but " + where);
                }
                continue;
            }
            cited_range = path + link.fragment; // for a ```cpp block that follows
        }
    }
    if (pictures < 5)
        error(1, "shows " + std::to_string(pictures) + " pictures; the walk shows at least 5");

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
        const std::size_t begin = headings[found[0]].line;
        // The entry runs to the next heading of the same or a higher level.
        const std::size_t level = doc[begin - 1].find(' ');
        std::size_t end = doc.size() + 1;
        for (std::size_t h = found[0] + 1; h < headings.size(); ++h)
            if (doc[headings[h].line - 1].find(' ') <= level) {
                end = headings[h].line;
                break;
            }
        bool code = false, test = false, math = false;
        for (std::size_t n = begin; n < end; ++n) {
            code = code || code_at[n];
            test = test || test_at[n];
            math = math || math_at[n];
        }
        if (!code)
            error(begin, label + " shows no C++ block");
        if (!test)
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
)";

const char* const kTests = R"(TEST_CASE("Sum") {
}
)";

// A complete walk over kListing: every label with math, a quoted block and a test.
std::string GoodWalk() {
    std::string doc = "# A walk\n\n";
    for (int p = 0; p < 5; ++p)
        doc += "![a picture](images/p.png)\n\n";
    for (const std::string& label : RequiredLabels())
        doc += "### " + label +
               ": something\n\n$x$\n\n"
               "[src/sum.h, lines 5 to 8](../src/sum.h#L5-L8):\n\n"
               "```cpp\nT Sum(T a, T b) {\n    T s = a + b;\n    return s;\n}\n```\n\n"
               "Test: [`TEST_CASE(\"Sum\")`](../tests/test_sum.cpp#L1)\n\n";
    return doc;
}

std::vector<std::string> Check(const std::string& doc, const std::string& listing = kListing) {
    return CheckWalk(SplitLines(doc), Files({{"src/sum.h", listing},
                                             {"tests/test_sum.cpp", kTests},
                                             {"docs/images/p.png", "png"}}));
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
}

bool Says(const std::vector<std::string>& errors, const std::string& what) {
    return Joined(errors).find(what) != std::string::npos;
}

} // namespace

TEST_CASE("docs map: the checker finds each kind of staleness") {
    REQUIRE(Joined(Check(GoodWalk())) == "");
    SUBCASE("the quoted code changed in the source, by a byte or a comment") {
        CHECK(Says(Check(GoodWalk(), Replace(kListing, "a + b", "b + a")),
                   "the ```cpp block is not src/sum.h#L5-L8 byte for byte"));
        CHECK(Says(Check(GoodWalk(), Replace(kListing, "    return s;", "    return s; // why")),
                   "byte for byte"));
        CHECK(Says(Check(GoodWalk(), Replace(kListing, "#pragma once\n", "#pragma once\n\n")),
                   "byte for byte"));
    }
    SUBCASE("a block without its link, or a link past the file's end") {
        CHECK(Says(
            Check(Replace(GoodWalk(), "[src/sum.h, lines 5 to 8](../src/sum.h#L5-L8):\n\n", "")),
            "a ```cpp block without a link"));
        CHECK(Says(Check(Replace(GoodWalk(), "#L5-L8)", "#L5-L80)")), "is not a range of lines"));
    }
    SUBCASE("a label without an entry, or with one that shows no code") {
        CHECK(Says(Check(Replace(GoodWalk(), "### E7: something", "### E77: something")),
                   "no entry for E7"));
        const std::string bare = GoodWalk() + "### Listing 2-5 again\n";
        CHECK(Says(Check(Replace(bare, "### Listing 2-5:", "### Listing 2-55:")),
                   "Listing 2-5 shows no C++ block"));
    }
    SUBCASE("a test, a file or a picture that does not exist") {
        CHECK(Says(Check(Replace(GoodWalk(), "TEST_CASE(\"Sum\")", "TEST_CASE(\"Product\")")),
                   "no such test in tests/test_sum.cpp"));
        CHECK(Says(Check(GoodWalk() + "See [the study](accuracy-gone.md).\n"),
                   "links to docs/accuracy-gone.md, which does not exist"));
        CHECK(Says(Check(Replace(GoodWalk(), "(images/p.png)", "(images/q.png)")),
                   "links to docs/images/q.png, which does not exist"));
        CHECK(Says(Check(Replace(GoodWalk(), "![a picture](images/p.png)\n\n", "")),
                   "shows 4 pictures"));
    }
    SUBCASE("a control byte, an indented code block") {
        CHECK(Says(Check(GoodWalk() + "the \v"
                                      "ec{CO}\n"),
                   "holds a control byte (11)"));
        CHECK(Says(Check(GoodWalk() + "\n    int x = 1;\n"), "an indented code block"));
    }
}

TEST_CASE("docs map: docs/chapter02.md is current") {
    const std::optional<Lines> doc = ReadSourceFile("docs/chapter02.md");
    REQUIRE_MESSAGE(doc, "docs/chapter02.md is missing");
    const std::vector<std::string> errors = CheckWalk(*doc, ReadSourceFile);
    CHECK_MESSAGE(errors.empty(), Joined(errors));
    // It opens with the book's own chapter online.
    std::string opening;
    for (std::size_t n = 0; n < std::min<std::size_t>(doc->size(), 8); ++n)
        opening += (*doc)[n];
    CHECK(opening.find("https://gabrielgambetta.com/computer-graphics-from-scratch/"
                       "02-basic-raytracing.html") != std::string::npos);
}

TEST_CASE("docs map: the probe output docs/chapter02.md quotes is what --probe prints") {
    // Each "<!-- chapter02_basic ARGS -->" line is followed by a ``` block of its output;
    // "<!-- chapter02_basic ARGS | lines A-B -->" quotes lines A to B of it.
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
        std::string command = line.substr(open.size(), line.size() - open.size() - close.size());
        int first = 1, last = 1 << 30;
        if (const std::size_t bar = command.find(" | lines "); bar != std::string::npos) {
            std::sscanf(command.c_str() + bar, " | lines %d-%d", &first, &last);
            command.resize(bar);
        }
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
        const int status = cgfs::RunCommandLine(
            args, out, err, [](const cgfs::WrittenScene&, const cgfs::Options&) { return 99; });
        CHECK_MESSAGE(status == 0, command << ": " << err.str());
        const Lines printed = SplitLines(out.str());
        std::string wanted;
        for (int i = first; i <= last && i <= static_cast<int>(printed.size()); ++i)
            wanted += printed[static_cast<std::size_t>(i - 1)] + "\n";
        CHECK_MESSAGE(quoted_text == wanted, "docs/chapter02.md:" << n + 1 << ": chapter02_basic "
                                                                  << command << " now prints\n"
                                                                  << wanted);
        n = k;
    }
    CHECK(quoted >= 5);
}
