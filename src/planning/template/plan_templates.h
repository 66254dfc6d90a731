// A plan's bending templates written, as `platefit template` and the
// viewer's Export template both make them: the plan's kept plates (numbered
// by their place in the plan, from 1) built, their templates built and
// checked, and written, nothing written when any of that fails.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "planning/bone/bone.h"
#include "planning/pipeline/exit_codes.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"
#include "planning/template/bending_template.h"

namespace platefit {

struct TemplatesExport {
    // ExitBadInput: no kept plate, an output that is the bone or cannot be
    // written; ExitPlacementFailed: a plate or a template could not be built.
    ExitCode code = ExitOk;
    std::string problem; // when code is not ExitOk
    std::vector<BendingTemplate> templates;
    std::vector<std::filesystem::path> written;

    bool ok() const { return code == ExitOk; }
};

// The templates of the kept plates of `plates` (a plan's, in its order) on
// the bone, written to out (or one file each beside it when separate).
// progress hears "plates" as they are built, then "templates" as each is made.
TemplatesExport exportTemplates(const Bone& bone, const Catalog& catalog,
                                const std::vector<PlannedPlate>& plates,
                                const std::vector<FractureLine>& fractures, const TemplateOptions& options,
                                const std::filesystem::path& out, bool separate,
                                Progress* progress = nullptr);

} // namespace platefit
