// Where a plate's picture is taken from: looking down the plate's normal at its
// centre, the patient's superior up on the image (anterior up when the plate
// faces up or down, as in the axial view), close enough that the plate and
// some bone around it fill the picture. Pure math, no GL.
#pragma once

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "render/camera.h"

namespace platefit {

struct PlateViewInput {
    Box bone;            // the whole bone: the clip planes hold all of it
    Box plate;           // the plate's shell
    glm::vec3 normal;    // the plate's normal at its centre (out of the bone)
    float aspect = 1.0f; // width / height of the picture
};

Camera plateCamera(const PlateViewInput& input);

} // namespace platefit
