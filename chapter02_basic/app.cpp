#include "app.h"

#include "image_file.h"
#include "render.h"

#include <ostream>

namespace cgfs {

int RunChapter02(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                 const ShowWindowFn& show_window) {
    Options options;
    try {
        options = ParseCommandLine(args);
    } catch (const UsageError& e) {
        err << "chapter02_basic: error: " << e.what() << "\n"
            << "Try 'chapter02_basic --help'.\n";
        return 2;
    }
    if (options.help) {
        out << Usage();
        return 0;
    }

    const Scene scene = Figure2_10Scene();
    Canvas canvas(options.Cw, options.Ch);
    Render(scene, canvas);

    if (!options.output)
        return show_window(scene, options, canvas);
    try {
        WriteImage(*options.output, canvas);
    } catch (const ImageFileError& e) {
        err << "chapter02_basic: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace cgfs
