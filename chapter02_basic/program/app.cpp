#include "chapter02_basic/program/app.h"

#include "chapter02_basic/diagrams/diagram.h"
#include "chapter02_basic/diagrams/diagram_picture.h"

#include "chapter02_basic/parallel/render_parallel.h"
#include "chapter02_basic/program/progress.h"
#include "chapter02_basic/program/scene_file.h"
#include "chapter02_basic/square/render_fill.h"
#include "chapter02_basic/square/square_probe.h"
#include "chapter02_basic/variants/probe.h"
#include "chapter02_basic/variants/variant.h"
#include "common/image_file.h"
#include "common/printable.h"
#include "common/system/file_identity.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <new>
#include <optional>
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

// Where the scene number that CheckRange names was written: the first one, in
// CheckRange's order (Vw, Vh, d, then each sphere's center and radius), that the
// precision's range does not hold (a center coordinate only when it is too large).
std::optional<ScenePlace> PlaceOutOfRange(const Variant& variant, const Scene& scene,
                                          const ScenePlaces& places) {
    const MagnitudeRange range = StatedRange(variant.precision);
    const std::pair<double, const ScenePlace*> first[] = {
        {scene.Vw, &places.Vw}, {scene.Vh, &places.Vh}, {scene.d, &places.d}};
    for (const auto& [v, place] : first)
        if (!range.Holds(v))
            return *place;
    for (std::size_t i = 0; i < scene.spheres.size() && i < places.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const double values[] = {s.center.x, s.center.y, s.center.z, s.radius};
        for (std::size_t k = 0; k < 4; ++k)
            if (k < 3 ? !range.HoldsCenter(values[k]) : !range.Holds(values[k]))
                return places.spheres[i][k];
    }
    return std::nullopt;
}

Replace ReplaceOf(const Options& options) {
    return options.force ? Replace::any : Replace::writable;
}

// Threads that cannot start (a process limit) are said once; the render goes on, on those
// that did.
void WarnOfThreads(const Options& options, std::ostream& err) {
    if (options.threads <= 1)
        return;
    const ThreadsStarted started = StartThreads(options.threads);
    if (started.count < options.threads)
        err << "chapter02_basic: warning: " << started.count << " of the " << options.threads
            << " threads asked for could start (" << started.reason << "); rendering on "
            << (started.count == 0 ? std::string("this thread alone")
                                   : std::to_string(started.count) + " threads")
            << "\n";
}

// A canvas of another shape than the viewport's stretches every sphere (docs/chapter02.md,
// "Try it"): said once, before a render, which goes on.
void WarnOfShape(const Options& options, const Scene& scene, std::ostream& err) {
    if (AspectsDiffer(options.Cw, options.Ch, scene))
        err << "chapter02_basic: warning: the " << options.Cw << "x" << options.Ch
            << " canvas is not the shape of the " << scene.Vw << " x " << scene.Vh
            << " viewport, so pixels are not square and spheres come out as ellipses; give "
               "them the same proportions (C_w / C_h = V_w / V_h)\n";
}

// Renders into a canvas allocated whole before the render and writes it to `output`,
// whose temporary exists before the render so that an unwritable folder fails at once.
int RenderToFile(const Options& options, const WrittenScene& scene, std::ostream& out,
                 std::ostream& err) {
    // The view's pixels only; its legend is in docs/views.md and the window's strip.
    try {
        ImageFileWriter writer(*options.output, ReplaceOf(options));
        Canvas canvas(options.Cw, options.Ch);
        ViewStats stats;
        ProgressLine progress(err, &err == &std::cerr && ProgressLine::StderrIsTerminal());
        RenderControl control;
        control.threads = options.threads;
        control.progress = [&](double fraction) { progress.Update(fraction); };
        const auto start = std::chrono::steady_clock::now();
        FillStats fill_stats;
        long fill_errors = -1;
        if (options.fill_given && options.view == View::error)
            fill_errors = RenderFillError(options.fill, options.variant, scene, canvas, control);
        else if (options.fill == Fill{})
            RenderView(options.view, options.variant, scene, canvas, &stats, control);
        else
            RenderFill(options.fill, options.variant, scene, canvas, control, &fill_stats);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        progress.Clear();
        writer.Write(canvas);
        writer.Commit();
        if (fill_errors >= 0)
            err << fill_errors
                << (options.fill.kind == FillKind::grid || options.fill.kind == FillKind::average
                        ? " pixels are more than one level off the certified average\n"
                        : " pixels are not the certified predominant color\n");
        else if (options.view == View::error)
            err << stats.differing_pixels << " pixels differ from the exact image\n";
        if (fill_stats.undecided_squares > 0)
            err << "chapter02_basic: note: " << fill_stats.undecided_squares
                << " squares were not settled at the refinement limit (docs/square.md)\n";
        // The window's line, from the same clock around the same call.
        if (options.time)
            out << "rendered " << Name(options.variant) << " " << Name(options.view)
                << (options.fill == Fill{} ? "" : " --fill " + Name(options.fill)) << " in " << ms
                << " ms" << std::endl;
        return 0;
    } catch (const ImageFileError& e) {
        err << "chapter02_basic: error: " << e.what() << "\n";
    } catch (const std::bad_alloc&) {
        err << "chapter02_basic: error: " << OutOfMemoryMessage(options.Cw, options.Ch) << "\n";
    }
    return 1;
}

} // namespace

bool AspectsDiffer(int Cw, int Ch, const Scene& scene) {
    const double canvas = static_cast<double>(Cw) / Ch, viewport = scene.Vw / scene.Vh;
    return !(std::abs(canvas / viewport - 1) <= 0.01);
}

std::string OutOfMemoryMessage(int Cw, int Ch) {
    return "out of memory for a " + std::to_string(Cw) + "x" + std::to_string(Ch) + " canvas";
}

int RunCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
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
    if (options.version) {
        out << "chapter02_basic " CGFS_VERSION
               " (Computer Graphics from Scratch, Chapter 2: Basic Raytracing)\n";
        return FinishOutput(out, err);
    }

    // The scene as written: for --precision exact, the file's decimals, not their doubles.
    WrittenScene written;
    ScenePlaces places;
    try {
        written = options.scene_path ? LoadWrittenScene(*options.scene_path, &places)
                                     : WrittenScene(Figure2_10Scene());
    } catch (const SceneError& e) {
        err << e.what() << "\n";
        return 2;
    }
    const Scene& scene = written.scene;
    if (const auto range_error = CheckRange(options.variant, scene)) {
        err << (options.scene_path ? PrintableName(*options.scene_path) : "chapter02_basic");
        if (const auto place = PlaceOutOfRange(options.variant, scene, places);
            place && options.scene_path)
            err << ":" << place->line << ":" << place->col;
        err << ": error: " << *range_error << "\n";
        return 2;
    }

    if (options.probe && !options.diagram) {
        try {
            PrintProbe(out, written, options.Cw, options.Ch, options.probe->first,
                       options.probe->second, options.variant);
            PrintSquareProbe(out, written, options.Cw, options.Ch, options.probe->first,
                             options.probe->second, options.variant);
        } catch (const PixelOffCanvas& e) {
            err << "chapter02_basic: error: " << e.what() << "\n";
            return 2;
        }
        return FinishOutput(out, err);
    }

    if (!options.output) {
        WarnOfShape(options, scene, err);
        WarnOfThreads(options, err);
        return show_window(written, options);
    }
    if (options.scene_path && SameFile(*options.scene_path, *options.output)) {
        err << "chapter02_basic: error: -o '" << PrintableName(*options.output)
            << "' is the scene file being read; writing it would destroy the scene\n";
        return 2;
    }
    if (options.diagram) {
        try {
            const Diagram diagram =
                MakeDiagram(scene, options.Cw, options.Ch, *options.diagram, options.probe);
            if (ImageFormatOf(*options.output) == ImageFormat::svg) {
                WriteVectorImage(*options.output, DiagramSvg(diagram), ReplaceOf(options));
            } else {
                Canvas picture(options.Cw, options.Ch);
                DrawDiagram(diagram, picture);
                WriteImage(*options.output, picture, ReplaceOf(options));
            }
        } catch (const PixelOffCanvas& e) {
            err << "chapter02_basic: error: " << e.what() << "\n";
            return 2;
        } catch (const ImageFileError& e) {
            err << "chapter02_basic: error: " << e.what() << "\n";
            return 1;
        }
        return 0;
    }
    WarnOfShape(options, scene, err);
    WarnOfThreads(options, err);
    return RenderToFile(options, written, out, err);
}

} // namespace cgfs
