// The ring element OBJ text (detail/catalog_io.h): faces, and each port as a
// named four-vertex `l` loop, read back and written byte for byte the same.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "mesh/mesh_io.h"
#include "planning/catalog/detail/catalog_io.h"

namespace platefit {

std::string portName(const glm::vec3& axis)
{
    for (int k = 0; k < 3; ++k) {
        if (std::abs(axis[(k + 1) % 3]) < 1e-6f && std::abs(axis[(k + 2) % 3]) < 1e-6f) {
            return std::string("port_") + (axis[k] < 0.0f ? '-' : '+') + "xyz"[k];
        }
    }
    // Off the axes (a bar of a shaped plate's layout): its angle, 4 decimals, no trailing zeros.
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", glm::degrees(std::atan2(double(axis.z), double(axis.x))));
    std::string angle = text;
    angle.erase(angle.find_last_not_of('0') + 1);
    if (angle.back() == '.') {
        angle.pop_back();
    }
    return "port_" + angle + "deg";
}

std::optional<glm::vec3> portDirection(const std::string& name)
{
    const std::string prefix = "port_";
    if (name.size() < prefix.size() + 2 || name.compare(0, prefix.size(), prefix) != 0) {
        return std::nullopt;
    }
    const std::string rest = name.substr(prefix.size());
    const std::string deg = "deg";
    if (rest.size() > deg.size() && rest.compare(rest.size() - deg.size(), deg.size(), deg) == 0) {
        const std::string number = rest.substr(0, rest.size() - deg.size());
        double angle = 0.0;
        const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), angle);
        if (error != std::errc() || end != number.data() + number.size() || !(std::abs(angle) <= 180.0)) {
            return std::nullopt;
        }
        const double radians = glm::radians(angle);
        return glm::vec3(float(std::cos(radians)), 0.0f, float(std::sin(radians)));
    }
    if (rest.size() != 2) {
        return std::nullopt;
    }
    const char sign = rest[0];
    const std::string axes = "xyz";
    const std::size_t k = axes.find(rest[1]);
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
            return fail(where + ": '" + line.name +
                        "' must be one port_<sign><axis> or port_<angle>deg loop of four "
                        "vertices");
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
