// Drawing one plate's picture (see plate_pictures.h).
#include "report/detail/plate_pictures.h"

#include "render/display_mesh.h"
#include "report/detail/plate_view.h"

namespace platefit {

std::string_view PlatePictures::legend()
{
    return "the plate (gold) on the bone (ivory), seen along the plate's normal, the patient's superior up "
           "(anterior up for a plate facing up or down); the inset shows the patient's axes";
}

Expected<std::unique_ptr<PlatePictures>> PlatePictures::create(const TriMesh& bone,
                                                               const PictureOptions& options)
{
    GpuMesh boneMesh;
    if (Status uploaded = boneMesh.upload(bone, facesOf(bone)); !uploaded) {
        return Error{uploaded.error()};
    }
    auto target = OffscreenTarget::create(options.size, options.samples);
    if (!target) {
        return Error{target.error()};
    }
    auto renderer = SceneRenderer::create();
    if (!renderer) {
        return Error{renderer.error()};
    }
    return std::unique_ptr<PlatePictures>(
        new PlatePictures(std::move(boneMesh), std::move(*target), std::move(*renderer)));
}

PlatePictures::PlatePictures(GpuMesh bone, OffscreenTarget target, std::unique_ptr<SceneRenderer> renderer)
    : m_bone(std::move(bone)), m_target(std::move(target)), m_renderer(std::move(renderer))
{
}

SceneContent plateScene(const GpuMesh& bone, const GpuMesh& plate, const PlateGeometry&)
{
    SceneContent content;
    content.bone = &bone;
    content.plates.push_back({&plate, PlateLook::Current});
    content.showInset = true;
    return content;
}

Expected<std::vector<std::uint8_t>> PlatePictures::draw(const PlateGeometry& plate)
{
    if (!plate.implant) {
        return fail("the plate was not built: " + plate.problem);
    }
    GpuMesh plateMesh;
    if (Status uploaded = plateMesh.upload(plate.implant->shell, Faces::ClosedOutward); !uploaded) {
        return Error{uploaded.error()};
    }
    const glm::ivec2 size = m_target.size();
    const Camera camera = plateCamera({m_bone.bounds(), plateMesh.bounds(), plate.placement.normal,
                                       static_cast<float>(size.x) / static_cast<float>(size.y)});
    m_target.bind();
    m_renderer->render(plateScene(m_bone, plateMesh, plate), camera, size, {0, 0, size.x, size.y});
    return m_target.readPixels();
}

} // namespace platefit
