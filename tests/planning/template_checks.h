// Shared steps of the bending template tests: plates built and handed to the
// template builder, and what every template must be (one closed, outward
// shell that does not cross itself, the bone under each ring).
#pragma once

#include <memory>
#include <vector>

#include "planning/pipeline/plate_pipeline.h"
#include "planning/template/bending_template.h"

namespace platefit::test {

// The shared skull_yahoo.stl as a surface; empty, with a message, when it is absent.
std::shared_ptr<const Surface> templateSkull();

// The plates built (shell and fit) and checked; numbered from 1.
std::vector<PlateGeometry> buildPlatesFor(const Surface& bone, const std::vector<PlannedPlate>& planned);

// The templates of the built plates; fails the test when they cannot be built.
std::vector<BendingTemplate> templatesOf(const Surface& bone, const std::vector<PlannedPlate>& planned,
                                         const std::vector<PlateGeometry>& built,
                                         const TemplateOptions& options = {});

// One closed, outward 2-manifold shell that does not cross itself (by the
// mesh room's checks, independent of the builder's own).
void checkPrintable(const TriMesh& shell);

// The same counted here, not by the mesh room: every edge is run once each
// way (by exactly two triangles, in opposite directions) and the signed
// volume (the divergence theorem over the triangles) is positive.
void checkEdgesPaired(const TriMesh& shell);

// Every ring's underside stands off the template's top by its gap to the bone
// (the fit's, along its screw axis) within 0.05 mm at its centre: the
// template is the bone under the plate.
void checkRingsStandOffByTheirGap(const TriMesh& shell, const PlateGeometry& plate);

// Every ring of the template's plates has a pilot hole measured from the
// wall built for it: the lines from its far corners (on the base, or a blind
// hole's bottom) up to the corners on the top they came from are the ring's
// screw axis within 0.5 degrees, its corners lie on a circle 1.5 mm across
// (within 0.02 mm) about that axis, and a ray 1 mm off the axis meets the
// top within 15 mm. A ray down the axis of a hole through passes through the template
// without meeting it; that of a blind hole first meets its bottom, flat and
// square to the axis at its stated depth below the rim's deepest corner, its
// corners at least kPilotHoleClearanceMm above the base, and the solid goes
// on at least 0.5 mm beyond it.
void checkPilotHoles(const BendingTemplate& made, const std::vector<PlateGeometry>& built);

// A screw's axis: from a ring's underside centre, unit, into the bone.
struct HoleAxis {
    glm::vec3 centre{0.0f};
    glm::vec3 screwAxis{0.0f, 0.0f, -1.0f};
};

// The same for one pilot hole's wall of the solid, about the axis.
void checkPilotHoleWall(const TemplateSolid& solid, const PilotHoleWall& wall, const HoleAxis& axis);

} // namespace platefit::test
