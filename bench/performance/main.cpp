// How fast Chapter 2 can go (docs/performance.md): measures, then writes the page and its
// plots.

#include "bench/bench_common.h"
#include "bench/performance/measure.h"
#include "bench/performance/report.h"
#include "chapter02_basic/program/scene_file.h"

#include <filesystem>
#include <iostream>
#include <system_error>

namespace fs = std::filesystem;
using namespace cgfs;
using namespace cgfs::performance;

int main(int argc, char** argv) {
    try {
        const Options options = ParseOptions(argc, argv);
        if (options.docs) { // before measuring, so that a bad folder fails at once
            std::error_code error;
            fs::create_directories(fs::path(*options.docs) / "images", error);
            if (error)
                throw WriteError(*options.docs + "/images: " + error.message());
        }
        Results results;
        {
            ProgressLine progress(std::cerr, ProgressLine::StderrIsTerminal());
            Measure(results, options, progress);
        }
        const std::string page = Markdown(results, options);
        std::cout << page;
        if (options.docs) {
            const fs::path dir = *options.docs;
            WriteText(dir / "images/perf_pixels.svg",
                      Plot("Time against canvas pixels, Figure 2-10, one thread", "pixels",
                           "ms per frame", results.by_pixels));
            WriteText(dir / "images/perf_spheres.svg",
                      Plot("Time against spheres, one thread", "spheres", "ms per frame",
                           results.by_spheres));
            WriteText(dir / "images/perf_threads.svg",
                      Plot("Speedup against threads", "threads", "x faster than one thread",
                           results.by_threads, false));
            WriteText(dir / "performance.md", page);
            std::cerr << "wrote " << (dir / "performance.md").string() << " and its plots\n";
        }
        return 0;
    } catch (const BenchOptionError& e) {
        std::cerr << "performance: error: " << e.what() << "\n";
        return 2;
    } catch (const WriteError& e) {
        std::cerr << "performance: error: " << e.what() << "\n";
        return 1;
    } catch (const SceneError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
}
