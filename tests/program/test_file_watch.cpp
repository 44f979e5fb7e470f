// FileWatch: a scene file's edit is seen once it settles, however it is written.

#include "chapter02_basic/program/file_watch.h"

#include "tests/fresh_folder.h"

#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

using namespace cgfs;

TEST_CASE("window: the scene file's watch") {
    const auto dir = FreshFolder("watch");
    const std::string path = (dir / "s.scene").string();
    std::ofstream(path) << "one";
    using namespace std::chrono_literals;
    FileWatch watch(path, 100ms);
    auto t = FileWatch::Clock::now();
    CHECK_FALSE(watch.Poll(t));
    SUBCASE("rewritten in place: once, after it settles") {
        std::ofstream(path) << "two, longer";
        CHECK_FALSE(watch.Poll(t += 10ms)); // just seen
        CHECK_FALSE(watch.Poll(t += 50ms)); // not yet settled
        CHECK(watch.Poll(t += 60ms));
        CHECK_FALSE(watch.Poll(t += 200ms)); // once
    }
    SUBCASE("emptied, then rewritten: read once it has stayed the same") {
        std::ofstream(path).close();
        CHECK_FALSE(watch.Poll(t += 10ms));
        std::ofstream(path) << "three";
        CHECK_FALSE(watch.Poll(t += 90ms));
        CHECK_FALSE(watch.Poll(t += 50ms));
        CHECK(watch.Poll(t += 60ms));
    }
    SUBCASE("replaced by rename, as editors do") {
        std::ofstream(dir / "new") << "one"; // same size, another inode
        std::filesystem::rename(dir / "new", path);
        CHECK_FALSE(watch.Poll(t += 10ms));
        CHECK(watch.Poll(t += 150ms));
    }
    SUBCASE("deleted, then created again") {
        std::filesystem::remove(path);
        CHECK_FALSE(watch.Poll(t += 10ms));
        CHECK_FALSE(watch.Poll(t += 500ms)); // gone: nothing to read
        std::ofstream(path) << "four";
        CHECK_FALSE(watch.Poll(t += 10ms));
        CHECK(watch.Poll(t += 150ms));
    }
}
