// The job the viewer's worker runs: the whole plate, shell included.
#include "app/model/implant_worker.h"

namespace platefit {

PlateGeometry buildPlateJob(const PlateJob& job)
{
    return computePlate(*job.surface, *job.catalog, job.plate,
                        PlateRequest{.buildShell = true,
                                     .fractures = job.fractures.get(),
                                     .fragmentOf = job.fragmentOf ? std::span<const std::uint32_t>(*job.fragmentOf)
                                                                  : std::span<const std::uint32_t>()});
}

} // namespace platefit
