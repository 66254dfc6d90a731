// What the viewer-state tests share (see app_fixtures.h).
#include "app_fixtures.h"

#include <doctest/doctest.h>

#include "core/file_io.h"
#include "mesh/mesh_io.h"
#include "support/synthetic_surfaces.h"

namespace platefit::test {

std::shared_ptr<const Catalog> builtinCatalog()
{
    auto catalog = Catalog::builtin();
    REQUIRE(catalog.ok());
    return std::make_shared<const Catalog>(std::move(*catalog));
}

std::filesystem::path writePlane(const std::filesystem::path& folder)
{
    std::filesystem::path path = folder / "plane.stl";
    REQUIRE(writeStl(path, planeMesh(100.0f, 1.0f)).ok());
    return path;
}

void planOnPlane(AppState& state, const std::filesystem::path& folder)
{
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({-20.0f, 0.0f, 0.0f}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({15.0f, 10.0f, 0.0f}).ok());
    state.setAngle(30.0f);
    state.moveMarker(6.0f, state.current().planned.centre + glm::vec3(6.0f, 5.0f, 0.0f));
    REQUIRE(state.current().planned.markers.size() == 1);
}

void buildAll(AppState& state, bool withCurrent)
{
    for (PlateJobTicket& ticket : state.takeJobs(withCurrent)) {
        CHECK(state.acceptResult(ticket.id, ticket.revision, buildPlateJob(ticket.job)));
    }
}

BoneVolume boneVolume(Volume volume)
{
    const IsoRange range = isoRange(volume);
    return {std::make_shared<const Volume>(std::move(volume)), range, ""};
}

std::string planText(const AppState& state, const std::filesystem::path& path)
{
    REQUIRE(savePlan(state.toPlan(), path).ok());
    auto text = readWholeFile(path);
    REQUIRE(text.ok());
    return *text;
}

} // namespace platefit::test
