// One home for a plate's report: its placement, baseline, rings, bridges,
// spans and fit as the JSON object `place --json`, `export --json` and
// `report` write, with the names of the issue (rings[].screw_mm,
// fit.area_within_1_5mm, ...). The caller adds what only it knows (load and
// write times, the surface's size).
#pragma once

#include <nlohmann/json.hpp>

#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"

namespace platefit {

// The report of a planned plate and what computePlate made of it. A plate that
// could not be built keeps every field, empty (no rings, fit null, 0 triangles)
// and says why in "problem"; one that was built but is not a physical plate
// also names the invariant it broke in "defect" ("pitch").
nlohmann::json plateReport(const PlannedPlate& planned, const PlateGeometry& geometry);

// {"plates": [...]}: the report of every plate, in plan order (`export --json`).
nlohmann::json platesReport(const std::vector<BuiltPlate>& plates);

} // namespace platefit
