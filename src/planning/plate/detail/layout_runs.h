// A shaped plate's layout as the order it is laid in: from the vertex nearest
// the plate's centre (its root) outward, in runs of bars that go on in one
// direction of the layout, each run starting at a vertex an earlier run (or
// the root) placed.
#pragma once

#include <vector>

#include "planning/catalog/catalog.h"

namespace platefit {

struct LayoutRun {
    std::vector<int> vertices; // the first one laid before the run
    std::vector<int> bars;     // layout bar indices, bars[k] joins vertices[k] and vertices[k + 1]
    std::vector<float> pitches;
    float angle = 0.0f; // of its direction in the layout, radians from +x toward +y
};

struct LayoutPlan {
    int root = 0;
    std::vector<LayoutRun> runs; // each starts at the root or a vertex of an earlier run
};

// The runs of a layout whose bars form a tree (the catalog checks it).
LayoutPlan planLayout(const PlateLayout& layout);

// Which port of its element vertex v gives bar `bar`: its rank among the bars at v.
int portOfBar(const PlateLayout& layout, int vertex, int bar);

} // namespace platefit
