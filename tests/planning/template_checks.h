// Shared steps of the bending template tests: plates built and handed to the
// template builder, and what every template must be (one closed, outward
// shell that does not cross itself, the bone under each ring).
#pragma once

#include <vector>

#include "planning/pipeline/plate_pipeline.h"
#include "planning/template/bending_template.h"

namespace platefit::test {

// The plates built (shell and fit) and checked; numbered from 1.
std::vector<PlateGeometry> buildPlatesFor(const Surface& bone, const std::vector<PlannedPlate>& planned);

// The templates of the built plates; fails the test when they cannot be built.
std::vector<BendingTemplate> templatesOf(const Surface& bone, const std::vector<PlannedPlate>& planned,
                                         const std::vector<PlateGeometry>& built,
                                         const TemplateOptions& options = {});

// One closed, outward 2-manifold shell that does not cross itself (by the
// mesh room's checks, independent of the builder's own).
void checkPrintable(const TriMesh& shell);

// Every ring's underside stands off the template's top by its gap to the bone
// (the fit's, along its screw axis) within 0.05 mm at its centre: the
// template is the bone under the plate.
void checkRingsStandOffByTheirGap(const TriMesh& shell, const PlateGeometry& plate);

// Every ring of the template's plates has a pilot hole measured from the
// wall built for it: the line through the middles of its corners on the top
// and on the base is the ring's screw axis within 0.5 degrees, its corners lie
// on a circle 1.5 mm across (within 0.02 mm) about that axis, and a ray down
// the axis passes through the template without meeting it, while one 1 mm
// off it meets the top.
void checkPilotHoles(const BendingTemplate& made, const std::vector<PlateGeometry>& built);

} // namespace platefit::test
