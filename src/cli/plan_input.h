// What the subcommands that turn a plan into files start from (export, report):
// their --plan and --out options, then the plan, the catalog and the plan's
// bone, loaded one way, with what loading noted printed, and the plan moved
// into LPS when it is older than that.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "core/expected.h"
#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/fragments/fragments.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"

namespace platefit {

struct PlanAndOut {
    Arguments arguments; // the subcommand's other options too
    std::string plan;
    std::string out;
};

// --plan and --out, both required, beside the subcommand's other options;
// fails with a usage error's message.
Expected<PlanAndOut> parsePlanAndOut(std::span<const std::string> words, std::vector<OptionSpec> others);

struct PlanInput {
    Plan plan;
    Catalog catalog;
    Bone bone;
    std::vector<FractureLine> fractures; // the plan's lines traced on the bone, in plan order
    std::vector<Fragment> fragments; // the bone's pieces (findFragments), where the plan puts them
    // Their numbers by triangle (fragmentNumbers: empty for one piece), for the fits' screws in each.
    std::vector<std::uint32_t> fragmentOf;
    // Printed already as "warning: ..."; kept for a report to show: the bone
    // changed since the plan was saved, the plan was moved into LPS.
    std::vector<std::string> warnings;
};

// Fails (an unreadable input: ExitBadInput) when the plan, the catalog or the
// bone cannot be read, or the plan has no plates.
Expected<PlanInput> loadPlanInput(const std::string& planPath, std::ostream& err, Progress* progress = nullptr);

} // namespace platefit
