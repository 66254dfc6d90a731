// What the viewer-state tests share: the built-in catalog, a flat bone on disk,
// a CT volume as the viewer holds it, and a plan as the JSON it saves.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "app/model/app_state.h"
#include "volume/volume.h"

namespace platefit::test {

std::shared_ptr<const Catalog> builtinCatalog();

// A flat 100 mm plate of bone in z = 0 saved as folder/plane.stl.
std::filesystem::path writePlane(const std::filesystem::path& folder);

// A plan on the flat bone (writePlane): one kept plate, and a current one
// turned to 30 deg with a dragged marker.
void planOnPlane(AppState& state, const std::filesystem::path& folder);

// Builds what the worker would build and hands it back as the worker would.
void buildAll(AppState& state, bool withCurrent);

// A volume as the viewer holds it once read.
BoneVolume boneVolume(Volume volume);

// The plan as savePlan writes it to path: what the tests of undo compare.
std::string planText(const AppState& state, const std::filesystem::path& path);

} // namespace platefit::test
