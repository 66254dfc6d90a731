// A shaped plate's layout in plates.json ("holes", "nodes", "bars"), read and
// checked so that every layout the catalog accepts can be made of ring
// elements and is one physical part: coordinates in range, a tree of bars,
// bars long enough for a piece of bar between the rims, ports at a vertex far
// enough apart for their tabs, nothing touching what it is not joined to.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/limits.h"
#include "planning/catalog/catalog.h"

namespace platefit {

// A layout fits in a 200 mm square: the longest plate is 35 mm, a whole
// mandible about 100 mm.
inline constexpr limits::Range kLayoutCoordinateMm{-100.0, 100.0, "mm"};
inline constexpr int kMinLayoutHoles = 2;  // one hole is no plate
inline constexpr int kMaxLayoutHoles = 32; // the longest real plates have about 20
inline constexpr int kMaxLayoutNodes = 8;
// The least bar between two rims, and between a bar or rim and anything it is not joined to, mm.
inline constexpr float kLayoutClearanceMm = 0.5f;

// Reads the layout of `plate` (a plates.json object) with the plate's ring
// outer diameter and bar width; `named` starts each message ("plate catalog
// 'x.json': plate 4 ('T5')").
Expected<PlateLayout> parseLayout(const nlohmann::json& plate, float ringOuterDiameter, float barWidth,
                                  const std::string& named);

// The checks of parseLayout on a layout already read: the problem, or Done.
Status checkLayout(const PlateLayout& layout, float ringOuterDiameter, float barWidth);

} // namespace platefit
