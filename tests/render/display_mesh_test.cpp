// Meshes prepared for drawing: the vertex-cache order keeps every triangle as
// it was (only the order changes), and a large bone's proxy has at most its
// triangle budget, lies on the bone, and looks like it: its silhouettes from
// the three standard views agree with the full mesh's (intersection over union
// of the covered pixels at least 98%), on a lumpy synthetic bone and on the
// shared skull subdivided to 1.6 M triangles when it is there.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "mesh/subdivide.h"
#include "planning/bone/surface.h"
#include "render/camera.h"
#include "render/display_mesh.h"
#include "render/offscreen_target.h"
#include "render/render_test_support.h"
#include "render/scene_renderer.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

// An ellipsoid with bumps and dents all over (so a silhouette has features to lose):
// 0.7 M triangles.
TriMesh lumpyBone()
{
    const glm::vec3 radii(60.0f, 45.0f, 70.0f);
    TriMesh mesh = test::ellipsoidMesh(radii, 720, 480);
    for (glm::vec3& p : mesh.positions) {
        const glm::vec3 d = glm::normalize(p);
        const float lumps =
            1.0f + 0.06f * std::sin(7.0f * std::atan2(d.y, d.x)) * std::sin(5.0f * std::acos(d.z));
        p *= lumps;
    }
    mesh.normals.clear();
    computeVertexNormals(mesh);
    return mesh;
}

// Each triangle as its smallest rotation of corners: the same set, whatever order they are in.
std::vector<glm::uvec3> canonicalTriangles(const TriMesh& mesh)
{
    std::vector<glm::uvec3> out;
    for (glm::uvec3 t : mesh.triangles) {
        while (t.x > t.y || t.x > t.z) {
            t = {t.y, t.z, t.x}; // a rotation keeps the winding
        }
        out.push_back(t);
    }
    std::sort(out.begin(), out.end(),
              [](glm::uvec3 a, glm::uvec3 b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
    return out;
}

struct SilhouetteRig {
    static constexpr glm::ivec2 size{320, 320};
    test::OsMesaContext context;
    std::unique_ptr<SceneRenderer> renderer;
    std::optional<OffscreenTarget> target;

    SilhouetteRig()
    {
        REQUIRE_MESSAGE(context.ok(), context.problem());
        auto created = SceneRenderer::create();
        REQUIRE_MESSAGE(created.ok(), (created.ok() ? "" : created.error()));
        renderer = std::move(*created);
        auto made = OffscreenTarget::create(size, 0);
        REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error()));
        target.emplace(std::move(*made));
    }

    // Which pixels the mesh covers, seen from a preset framed on bounds.
    std::vector<bool> covered(const TriMesh& mesh, ViewPreset preset, const Box& bounds)
    {
        GpuMesh gpu;
        REQUIRE(gpu.upload(mesh, Faces::TwoSided).ok());
        Camera camera;
        camera.setPreset(preset);
        camera.frame(bounds, 1.0f);
        SceneContent content;
        content.bone = &gpu;
        content.showInset = false;
        target->bind();
        renderer->render(content, camera, size, glm::ivec4(0, 0, size));
        const test::Image image{size.x, size.y, target->readPixels()};
        std::vector<bool> mask;
        for (int y = 0; y < size.y; ++y) {
            for (int x = 0; x < size.x; ++x) {
                mask.push_back(!test::near(image.atPixel(x, y), renderer->style().background, 0.02f));
            }
        }
        return mask;
    }
};

// Intersection over union of two masks.
double agreement(const std::vector<bool>& a, const std::vector<bool>& b)
{
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i] ? 1 : 0;
        either += a[i] || b[i] ? 1 : 0;
    }
    return either == 0 ? 0.0 : double(both) / double(either);
}

void checkProxy(const TriMesh& bone, const std::string& name)
{
    const BoneDisplay display = prepareBoneDisplay(bone);
    REQUIRE(display.proxy.has_value());
    const TriMesh& proxy = *display.proxy;
    CHECK(proxy.triangles.size() <= proxyTriangleLimit);
    CHECK(proxy.triangles.size() > proxyTriangleLimit / 2); // a proxy, not a blob
    CHECK(proxy.normals.size() == proxy.positions.size());
    CHECK(proxy.positions.size() < bone.positions.size()); // only the vertices it uses
    // Every proxy vertex is a vertex of the bone: on its surface.
    auto surface = Surface::build(std::make_shared<const TriMesh>(bone));
    REQUIRE(surface.ok());
    float worst = 0.0f;
    for (std::size_t v = 0; v < proxy.positions.size(); v += 7) {
        worst = std::max(worst, (*surface)->closestPoint(proxy.positions[v])->distance);
    }
    CHECK(worst < 1e-3f);

    SilhouetteRig rig;
    const Box bounds = boundingBox(bone);
    for (const auto& [preset, view] : {std::pair{ViewPreset::Coronal, std::string("coronal")},
                                       std::pair{ViewPreset::Sagittal, std::string("sagittal")},
                                       std::pair{ViewPreset::Axial, std::string("axial")}}) {
        const double iou = agreement(rig.covered(bone, preset, bounds), rig.covered(proxy, preset, bounds));
        INFO(name << " " << view << ": silhouettes agree on " << 100.0 * iou << "% of the covered pixels");
        CHECK(iou >= 0.98);
    }
}

} // namespace

TEST_CASE("the silhouette measure tells a proxy too coarse to stand in for the bone")
{
    const TriMesh lumpy = lumpyBone();
    const TriMesh blob = simplifiedProxy(lumpy, 60);
    CHECK(blob.triangles.size() <= 60);
    SilhouetteRig rig;
    const Box bounds = boundingBox(lumpy);
    CHECK(agreement(rig.covered(lumpy, ViewPreset::Coronal, bounds),
                    rig.covered(blob, ViewPreset::Coronal, bounds)) < 0.98);
}

TEST_CASE("the vertex-cache order keeps every triangle, winding and all")
{
    TriMesh mesh = test::ellipsoidMesh({30.0f, 20.0f, 25.0f}, 48, 32);
    const TriMesh before = mesh;
    optimizeVertexCache(mesh);
    CHECK(mesh.positions == before.positions);
    CHECK(mesh.triangles != before.triangles); // reordered
    CHECK(canonicalTriangles(mesh) == canonicalTriangles(before));
    CHECK(checkShell(mesh).closedOutward() == checkShell(before).closedOutward());
}

TEST_CASE("a small bone gets no proxy; a large one a proxy that looks like it")
{
    const TriMesh small = test::sphereMesh(30.0f, 5); // a closed icosphere, 20 k triangles
    const BoneDisplay display = prepareBoneDisplay(small);
    CHECK_FALSE(display.proxy.has_value());
    CHECK(display.faces == Faces::ClosedOutward);
    CHECK(canonicalTriangles(display.full) == canonicalTriangles(small));

    const TriMesh lumpy = lumpyBone();
    REQUIRE(lumpy.triangles.size() > 4 * proxyTriangleLimit);
    checkProxy(lumpy, "lumpy ellipsoid");
}

TEST_CASE("the skull subdivided to 1.6 M triangles: its proxy looks like it")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is absent");
        return;
    }
    auto loaded = loadMesh(skull);
    REQUIRE(loaded.ok());
    TriMesh fine = subdivideMidpoint(loaded->mesh, 2);
    computeVertexNormals(fine);
    checkProxy(fine, "skull x16");
}
