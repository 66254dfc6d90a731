// Loading a plan with its catalog and bone (see plan_input.h).
#include "cli/plan_input.h"

#include "cli/detail/input_surface.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/fracture/planned_bone.h"
#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan_frame.h"

namespace platefit {

Expected<PlanAndOut> parsePlanAndOut(std::span<const std::string> words, std::vector<OptionSpec> others)
{
    others.push_back({"plan", true});
    others.push_back({"out", true});
    auto arguments = Arguments::parse(words, others);
    if (!arguments) {
        return Error{arguments.error()};
    }
    auto plan = arguments->required("plan");
    auto out = arguments->required("out");
    if (!plan || !out) {
        return Error{!plan ? plan.error() : out.error()};
    }
    return PlanAndOut{std::move(*arguments), std::move(*plan), std::move(*out)};
}

Expected<PlanInput> loadPlanInput(const std::string& planPath, std::ostream& err, Progress* progress)
{
    auto plan = loadPlan(planPath);
    if (!plan) {
        return Error{plan.error()};
    }
    if (plan->plates.empty()) {
        return fail("plan '" + planPath + "' has no plates");
    }
    auto catalog = Catalog::builtin();
    if (!catalog) {
        return Error{catalog.error()};
    }
    if (const std::optional<std::string> problem = armMarkersProblem(*plan, *catalog)) {
        return fail("plan '" + planPath + "': " + *problem);
    }
    auto scanned = loadBone(surfaceSourceOf(*plan), progress);
    if (!scanned) {
        return Error{scanned.error()};
    }
    printLoadWarnings(scanned->report, err);
    // The plates sit on the bone split and with its fragments where the plan put them.
    auto bone = plannedBone(*scanned, plan->fractures, plan->fragments, catalog->path().maxSpan);
    if (!bone) {
        return fail("plan '" + planPath + "': " + bone.error());
    }
    auto fractures = traceFractures(*bone->surface, plan->fractures, catalog->path().maxSpan);
    if (!fractures) {
        return fail("plan '" + planPath + "': " + fractures.error());
    }
    std::vector<Fragment> fragments = findFragments(bone->mesh());
    std::vector<std::uint32_t> fragmentOf = fragmentNumbers(fragments, bone->mesh().triangles.size());
    PlanInput input{std::move(*plan),      std::move(*catalog),  std::move(*bone),       std::move(*fractures),
                    std::move(fragments), std::move(fragmentOf), {}};
    for (auto warning :
         {boneChangedWarning(input.plan, input.bone), movePlanIntoLps(input.plan, input.bone)}) {
        if (warning) {
            err << "warning: " << *warning << '\n';
            input.warnings.push_back(std::move(*warning));
        }
    }
    return input;
}

} // namespace platefit
