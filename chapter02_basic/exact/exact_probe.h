#pragma once
// --probe X,Y under --precision exact: the ray and each sphere's coefficients as rationals,
// every decision exact (docs/exact.md).

#include "chapter02_basic/exact/probe_report.h"
#include "chapter02_basic/exact/written_scene.h"

namespace cgfs {

// The report of canvas pixel (x, y) of a Cw x Ch canvas, the scene as written; the caller
// checks that the pixel is on the canvas, and fills the field of view.
ProbeReport ExactReport(const WrittenScene& scene, int Cw, int Ch, int x, int y);

} // namespace cgfs
