// The OBJ files platefit_ring_generator writes into rings/: the three ring
// elements of straight plates and the junctions of the built-in shaped plates
// (committed so that they can be looked at and printed; a test checks that
// they equal what the generator makes).
#include <algorithm>
#include <cstdio>

#include "planning/catalog/catalog_rings.h"
#include "planning/catalog/detail/catalog_embedded.h"
#include "planning/catalog/detail/catalog_io.h"

namespace platefit {

namespace {

std::string dimensionsLine(const RingDimensions& dims, bool hole)
{
    char line[300];
    std::snprintf(line, sizeof line,
                  "mm; centre at the origin, bottom y = 0, top y = %.3f, normal +y; outer diameter %.3f, ",
                  dims.thickness, dims.outerDiameter);
    std::string text = line;
    if (hole) {
        std::snprintf(line, sizeof line, "hole %.3f, countersink %.3f, ", dims.holeDiameter,
                      dims.countersinkDiameter);
        text += line;
    } else {
        text += "no screw hole, ";
    }
    std::snprintf(line, sizeof line, "bar width %.3f", dims.barWidth);
    return text + line;
}

// One junction file and the plates' vertices that are made of it.
struct Junction {
    std::string name;
    std::string body; // the OBJ text without its header, to find equal elements
    RingElement element;
    RingDimensions dimensions;
    bool node = false;
    std::vector<std::string> users; // "T5 hole 1"
};

} // namespace

Expected<std::vector<RingFile>> generateRingFiles(const RingDimensions& dims)
{
    const glm::vec3 minusZ(0, 0, -1), plusZ(0, 0, 1), plusX(1, 0, 0);
    const struct {
        const char* kind;
        std::vector<glm::vec3> ports;
    } kinds[] = {{"end", {minusZ}}, {"middle", {minusZ, plusZ}}, {"angle", {minusZ, plusX}}};
    std::vector<RingFile> files;
    for (const auto& kind : kinds) {
        Expected<RingElement> ring = generateRing(dims, kind.ports);
        if (!ring) {
            return fail(ring.error());
        }
        const std::string header = std::string("platefit ring element '") + kind.kind +
                                   "', written by platefit_ring_generator from rings/plates.json: do not "
                                   "edit.\n# " +
                                   dimensionsLine(dims, true);
        files.push_back({std::string("ring_") + kind.kind + ".obj", ringObjText(*ring, header)});
    }
    return files;
}

Expected<std::vector<RingFile>> generateJunctionFiles(const std::vector<PlateSpec>& plates)
{
    std::vector<Junction> junctions;
    for (const PlateSpec& plate : plates) {
        if (plate.straight()) {
            continue;
        }
        const RingDimensions dims = ringDimensions(plate);
        for (int v = 0; v < plate.layout.vertices(); ++v) {
            const std::vector<glm::vec3> axes = vertexPortAxes(plate.layout, v);
            if (axes.size() < 3) {
                continue; // ends and bends of an arm: no junction
            }
            const bool node = plate.layout.isNode(v);
            Expected<RingElement> element = node ? generateNode(dims, axes) : generateRing(dims, axes);
            if (!element) {
                return fail("plate '" + plate.id + "': " + element.error());
            }
            const int index = node ? v - plate.holes() : v;
            const std::string user = plate.id + (node ? " node " : " hole ") + std::to_string(index);
            std::string body = ringObjText(*element, "");
            auto same = std::find_if(junctions.begin(), junctions.end(),
                                     [&](const Junction& junction) { return junction.body == body; });
            if (same != junctions.end()) {
                same->users.push_back(user);
                continue;
            }
            const std::string name =
                std::string(node ? "node_" : "ring_") + plate.id + "_" + std::to_string(index) + ".obj";
            junctions.push_back({name, std::move(body), std::move(*element), dims, node, {user}});
        }
    }
    std::vector<RingFile> files;
    for (const Junction& junction : junctions) {
        std::string users;
        for (const std::string& user : junction.users) {
            users += (users.empty() ? "" : ", ") + user;
        }
        const std::string header =
            "platefit layout element '" + junction.name.substr(0, junction.name.size() - 4) +
            "', written by platefit_ring_generator from rings/plates.json: do not edit.\n# the " +
            (junction.node ? "node" : "ring") + " of " + users +
            " (layout vertices count from 0, holes then nodes, as the bars index them)\n# " +
            dimensionsLine(junction.dimensions, !junction.node) +
            "\n# a port per bar at the vertex, in the order of the layout's bars (layout +x is local +z, "
            "layout "
            "+y local +x);\n# a port off the axes is named by its angle about +y from +x toward +z, in "
            "degrees";
        files.push_back({junction.name, ringObjText(junction.element, header)});
    }
    return files;
}

Expected<std::vector<RingFile>> generateBuiltinRingFiles()
{
    Expected<std::vector<PlateSpec>> plates =
        parsePlates(embedded::rings("plates.json"), "built-in plates.json");
    if (!plates) {
        return fail(plates.error());
    }
    Expected<RingDimensions> dimensions = sharedRingDimensions(*plates);
    if (!dimensions) {
        return fail(dimensions.error());
    }
    Expected<std::vector<RingFile>> files = generateRingFiles(*dimensions);
    Expected<std::vector<RingFile>> junctions = generateJunctionFiles(*plates);
    if (!files || !junctions) {
        return fail(!files ? files.error() : junctions.error());
    }
    files->insert(files->end(), junctions->begin(), junctions->end());
    return files;
}

} // namespace platefit
