#pragma once
// The chapter's geometry as a drawing (as its Figures 2-3, 2-9 and 2-10 draw it): the
// camera, the viewport at distance d, the field of view's edges, each sphere, and the
// ray of one pixel with its points at t = 1, t1 and t2.

#include "chapter02_basic/scene.h"
#include "common/color.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cgfs {

// side: the y-z plane (z to the right, y up), as seen from the camera's right; top: the
// x-z plane (x to the right, z up the page), as seen from above.
enum class DiagramPlane { side, top };
std::string Name(DiagramPlane plane);
std::optional<DiagramPlane> ParseDiagramPlane(const std::string& text);

// A point of the plane: h across the page, v up it, in world units.
struct PlanePoint {
    double h, v;
};

// A sphere as the plane shows it: its cut by the plane, or, where the plane misses it,
// its outline seen along the third axis.
struct DiagramCircle {
    int sphere;
    PlanePoint center;
    double radius;
    bool cut; // false: the outline of a sphere that lies off the plane
    Color color;
};

// A point of the probed pixel's ray: t = 1 (V), or a sphere's t1 or t2.
struct DiagramMark {
    std::string name; // "t = 1 (V)", "t1", "t2"
    int sphere;       // -1 for V
    double t;
    PlanePoint at;
    bool chosen; // the root TraceRay kept: closest_t
};

struct Diagram {
    DiagramPlane plane;
    double viewport_side, d; // V_h (side) or V_w (top), and d
    double fov_degrees;      // 2 atan(viewport_side / 2d)
    std::vector<DiagramCircle> circles;
    std::optional<std::pair<int, int>> pixel; // the probed pixel's C_x, C_y
    PlanePoint ray_end;                       // where the drawn ray stops
    std::vector<DiagramMark> marks;           // V first, then each sphere's roots
    PlanePoint low, high;                     // what the drawing must show
};

// The diagram of the scene in `plane`, with the ray of canvas pixel `pixel` (of a Cw x Ch
// canvas) when one is given: Listings 2-3 to 2-5 in double with the book's formula, as
// --probe prints them. Throws PixelOffCanvas for a pixel off the canvas.
Diagram MakeDiagram(const Scene& scene, int Cw, int Ch, DiagramPlane plane,
                    std::optional<std::pair<int, int>> pixel);

// The diagram as an SVG document (it renders in a browser and in GitHub's Markdown).
std::string DiagramSvg(const Diagram& diagram);

} // namespace cgfs
