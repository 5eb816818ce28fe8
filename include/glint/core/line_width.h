// The widest edge line glint draws: the scene's `lines { width }` is checked against it and
// the line rasterizer clamps to it. Here in core/ so that scene/ need not include raster/.
#pragma once

namespace glint {

// Widest line drawn: an edge line wider than a tile is not an edge line any more, and the
// bound keeps a segment's bin footprint (its box grown by half the width) small.
inline constexpr float kMaxLineWidth = 64.0f;

}  // namespace glint
