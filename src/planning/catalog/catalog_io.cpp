// Reading plates.json and ring element OBJs, and writing the OBJ text the ring
// generator commits to rings/.
#include "planning/catalog/detail/catalog_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "mesh/mesh_io.h"

#include "planning/catalog/detail/catalog_settings.h"

namespace platefit {

namespace {

using nlohmann::json;

// Reads one positive number of a plate; `where` is "plates.json: plate 2 ('M-4320')".
Expected<float> positiveField(const json& plate, const char* key, const std::string& where)
{
    if (!plate.contains(key)) {
        return fail(where + ": missing field '" + key + "'");
    }
    const json& value = plate[key];
    if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>())) {
        return fail(where + ": field '" + key + "' must be a positive number");
    }
    return value.get<float>();
}

Expected<PlateSpec> parsePlate(const json& plate, const std::vector<PlateSystem>& systems,
                               const std::string& where)
{
    if (!plate.is_object()) {
        return fail(where + ": must be an object");
    }
    PlateSpec spec;
    for (const char* key : {"article", "description"}) {
        if (!plate.contains(key) || !plate[key].is_string() || plate[key].get<std::string>().empty()) {
            return fail(where + ": field '" + key + "' must be a non-empty string");
        }
    }
    spec.id = plate["article"].get<std::string>();
    spec.description = plate["description"].get<std::string>();
    const std::string named = where + " ('" + spec.id + "')";
    if (!plate.contains("pitches") || !plate["pitches"].is_array() || plate["pitches"].empty()) {
        return fail(named + ": field 'pitches' must be a non-empty list of numbers");
    }
    struct Dimension {
        const char* key;
        float* target;
    };
    const Dimension dimensions[] = {{"thickness", &spec.thickness},
                                    {"ring_outer_diameter", &spec.ringOuterDiameter},
                                    {"hole_diameter", &spec.holeDiameter},
                                    {"countersink_diameter", &spec.countersinkDiameter},
                                    {"bar_width", &spec.barWidth}};
    for (const Dimension& dimension : dimensions) {
        Expected<float> value = positiveField(plate, dimension.key, named);
        if (!value) {
            return fail(value.error());
        }
        *dimension.target = *value;
    }
    for (const json& pitch : plate["pitches"]) {
        if (!pitch.is_number() || !(pitch.get<double>() > spec.ringOuterDiameter)) {
            return fail(named + ": every pitch must be a number larger than the ring outer diameter");
        }
        spec.pitches.push_back(pitch.get<float>());
    }
    spec.layout = straightLayout(spec.pitches);
    spec.article = spec.id;
    if (!(spec.holeDiameter < spec.countersinkDiameter && spec.countersinkDiameter < spec.ringOuterDiameter &&
          spec.barWidth < spec.ringOuterDiameter)) {
        return fail(named +
                    ": needs hole < countersink < ring outer diameter and bar width < ring outer diameter");
    }
    Expected<PlateSystem> system = systemOfPlate(plate, systems, named);
    if (!system) {
        return fail(system.error());
    }
    spec.system = std::move(*system);
    return spec;
}

} // namespace

Expected<ParsedCatalog> parseCatalog(std::string_view text, const std::string& source)
{
    json document;
    try {
        document = json::parse(text);
    } catch (const json::exception& error) {
        // parse_error, and out_of_range for a number no double holds (1e400).
        return fail("cannot read plate catalog '" + source + "': not valid JSON (" + error.what() + ")");
    }
    const std::string where = "plate catalog '" + source + "'";
    if (!document.is_object()) {
        return fail(where + ": expected a JSON object");
    }
    if (!document.contains("format_version") || !document["format_version"].is_number_integer()) {
        return fail(where + ": missing field 'format_version'");
    }
    if (document["format_version"].get<int>() != plateCatalogFormatVersion) {
        return fail(where + ": format_version " + document["format_version"].dump() +
                    " is not supported (expected " + std::to_string(plateCatalogFormatVersion) + ")");
    }
    if (!document.contains("plates") || !document["plates"].is_array() || document["plates"].empty()) {
        return fail(where + ": field 'plates' must be a non-empty list");
    }
    Expected<CatalogSettings> settings = parseCatalogSettings(document, where);
    if (!settings) {
        return fail(settings.error());
    }
    Expected<std::vector<PlateSystem>> systems = parsePlateSystems(document, where);
    if (!systems) {
        return fail(systems.error());
    }
    std::vector<PlateSpec> plates;
    for (std::size_t i = 0; i < document["plates"].size(); ++i) {
        Expected<PlateSpec> plate =
            parsePlate(document["plates"][i], *systems, where + ": plate " + std::to_string(i + 1));
        if (!plate) {
            return fail(plate.error());
        }
        for (const PlateSpec& earlier : plates) {
            if (earlier.id == plate->id) {
                return fail(where + ": article '" + plate->id + "' is listed twice");
            }
        }
        plates.push_back(std::move(*plate));
    }
    return ParsedCatalog{std::move(plates), *settings};
}

Expected<std::vector<PlateSpec>> parsePlates(std::string_view text, const std::string& source)
{
    Expected<ParsedCatalog> parsed = parseCatalog(text, source);
    if (!parsed) {
        return fail(parsed.error());
    }
    return std::move(parsed->plates);
}

std::string portName(const glm::vec3& axis)
{
    const int k = std::abs(axis.x) > 0.5f ? 0 : std::abs(axis.y) > 0.5f ? 1 : 2;
    return std::string("port_") + (axis[k] < 0.0f ? '-' : '+') + "xyz"[k];
}

std::optional<glm::vec3> portDirection(const std::string& name)
{
    const std::string prefix = "port_";
    if (name.size() != prefix.size() + 2 || name.compare(0, prefix.size(), prefix) != 0) {
        return std::nullopt;
    }
    const char sign = name[prefix.size()];
    const std::string axes = "xyz";
    const std::size_t k = axes.find(name[prefix.size() + 1]);
    if ((sign != '+' && sign != '-') || k == std::string::npos) {
        return std::nullopt;
    }
    glm::vec3 direction(0.0f);
    direction[static_cast<int>(k)] = sign == '+' ? 1.0f : -1.0f;
    return direction;
}

Expected<RingElement> parseRingObj(std::string_view text, const std::string& source)
{
    const std::string where = "ring element '" + source + "'";
    if (text.empty()) {
        return fail(where + ": missing or empty");
    }
    auto content = parseObj(text, where + ": ");
    if (!content) {
        return Error{content.error()};
    }
    RingElement ring;
    ring.mesh = std::move(content->mesh);
    for (const ObjPolyline& line : content->polylines) {
        const std::optional<glm::vec3> direction = portDirection(line.name);
        if (!direction || line.lines != 1 || line.vertices.size() != 4) {
            return fail(where + ": '" + line.name + "' must be one port_<sign><axis> loop of four vertices");
        }
        RingPort port{line.name, *direction, {}};
        std::copy(line.vertices.begin(), line.vertices.end(), port.loop.begin());
        ring.ports.push_back(std::move(port));
    }
    if (ring.mesh.triangles.empty() || ring.ports.empty()) {
        return fail(where + ": needs faces and at least one port");
    }
    return ring;
}

std::string ringObjText(const RingElement& ring, const std::string& comment)
{
    std::string text = "# " + comment + "\n";
    char line[128];
    // Rounding first and adding +0 turns a tiny negative into 0, never "-0.000000",
    // so equal geometry always prints the same.
    auto fixed = [](float v) { return std::round(static_cast<double>(v) * 1e6) / 1e6 + 0.0; };
    for (const glm::vec3& p : ring.mesh.positions) {
        std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", fixed(p.x), fixed(p.y), fixed(p.z));
        text += line;
    }
    text += "o ring\ng ring\n";
    for (const glm::uvec3& t : ring.mesh.triangles) {
        std::snprintf(line, sizeof line, "f %u %u %u\n", t.x + 1, t.y + 1, t.z + 1);
        text += line;
    }
    for (const RingPort& port : ring.ports) {
        // The OBJ reader (tinyobjloader) drops a group holding only lines when the next `g` starts,
        // but keeps it at an `o`: each port is its own object and group.
        text += "o " + port.name + "\ng " + port.name + "\n";
        std::snprintf(line, sizeof line, "l %u %u %u %u\n", port.loop[0] + 1, port.loop[1] + 1,
                      port.loop[2] + 1, port.loop[3] + 1);
        text += line;
    }
    return text;
}

} // namespace platefit
