#include "app.h"

#include "image_file.h"
#include "scene_file.h"
#include "variants/probe.h"
#include "variants/variant.h"

#include <chrono>
#include <ostream>

namespace cgfs {

namespace {

// Text that cannot be written (a full disk, a closed pipe) is a failure too.
int FinishOutput(std::ostream& out, std::ostream& err) {
    out.flush();
    if (out)
        return 0;
    err << "chapter02_basic: error: cannot write to standard output\n";
    return 1;
}

} // namespace

double TimedRender(const Variant& variant, const Scene& scene, Canvas& canvas) {
    const auto start = std::chrono::steady_clock::now();
    RenderVariant(variant, scene, canvas);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

int RunChapter02(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                 const ShowWindowFn& show_window) {
    Options options;
    try {
        options = ParseCommandLine(args);
    } catch (const UsageError& e) {
        err << "chapter02_basic: error: " << e.what() << " (see --help)\n";
        return 2;
    }
    if (options.help) {
        out << Usage();
        return FinishOutput(out, err);
    }

    Scene scene;
    try {
        scene = options.scene_path ? LoadSceneFile(*options.scene_path) : Figure2_10Scene();
    } catch (const SceneError& e) {
        err << e.what() << "\n";
        return 2;
    }
    if (const auto range_error = CheckRange(options.variant, scene)) {
        err << (options.scene_path ? *options.scene_path : "chapter02_basic")
            << ": error: " << *range_error << "\n";
        return 2;
    }

    if (options.probe) {
        try {
            PrintProbe(out, scene, options.Cw, options.Ch, options.probe->first,
                       options.probe->second, options.variant);
        } catch (const UsageError& e) { // off the canvas
            err << "chapter02_basic: error: " << e.what() << "\n";
            return 2;
        }
        return FinishOutput(out, err);
    }

    Canvas canvas(options.Cw, options.Ch);
    const double render_ms = TimedRender(options.variant, scene, canvas);

    if (!options.output)
        return show_window(scene, options, canvas, render_ms);
    try {
        WriteImage(*options.output, canvas);
    } catch (const ImageFileError& e) {
        err << "chapter02_basic: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace cgfs
