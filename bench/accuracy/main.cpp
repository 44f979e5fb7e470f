// The accuracy study (docs/accuracy.md): every variant of the chapter's arithmetic
// on the Figure 2-10 scene and on every extreme scene, timed, and compared pixel
// for pixel with the exact image.

#include "bench/accuracy/options.h"
#include "bench/accuracy/report.h"
#include "bench/accuracy/study.h"
#include "chapter02_basic/program/scene_file.h"
#include "common/image_file.h"

#include <iostream>

using namespace cgfs;
using namespace cgfs::accuracy;

int main(int argc, char** argv) {
    try {
        const StudyOptions options = ParseOptions(argc, argv);
        if (options.docs) { // before the long measurement, so that a bad folder fails at once
            std::error_code error;
            const fs::path images = fs::path(*options.docs) / "images";
            fs::create_directories(images, error);
            if (error)
                throw WriteError(images.string() + ": " + error.message());
        }
        const std::vector<StudyScene> scenes = LoadScenes(options);
        std::vector<SceneResult> results;
        ProgressLine progress(std::cerr, ProgressLine::StderrIsTerminal());
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            results.push_back(Measure(scenes[k], options.reps, options.threads, progress,
                                      double(k) / scenes.size(), 1.0 / scenes.size()));
            progress.Clear();
            PrintTable(std::cout, results.back());
        }
        if (options.docs) {
            WriteDocs(*options.docs, results, options);
            std::cout << "wrote " << (fs::path(*options.docs) / "accuracy.md").string()
                      << " and its error maps\n";
        }
        return 0;
    } catch (const StudyError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 2;
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const WriteError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 1;
    } catch (const ImageFileError& e) {
        std::cerr << "accuracy_study: error: " << e.what() << "\n";
        return 1;
    }
}
