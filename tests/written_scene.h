#pragma once
// A scene as written, which the exact image takes, parsed from text or loaded from a file;
// and the scene files of a folder, in name order, and of the chapter.

#include "chapter02_basic/program/scene_file.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

inline cgfs::WrittenScene Parsed(const std::string& text) {
    return cgfs::ParseWrittenScene(text, "test.scene");
}

inline cgfs::WrittenScene Loaded(const std::filesystem::path& file) {
    return cgfs::LoadWrittenScene(file.string());
}

inline std::vector<std::filesystem::path> ScenesIn(const std::string& dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".scene")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// The chapter's scenes and its extreme scenes.
inline std::vector<std::filesystem::path> ShippedScenes() {
    const std::string root = CGFS_SOURCE_DIR "/chapter02_basic/scenes";
    std::vector<std::filesystem::path> files = ScenesIn(root);
    for (const auto& file : ScenesIn(root + "/extreme"))
        files.push_back(file);
    return files;
}
