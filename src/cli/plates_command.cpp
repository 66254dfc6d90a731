// `platefit plates`: the plate catalog, one plate per line, or (--json) every
// plate with its layout and dimensions for a program to read.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "core/number_text.h"
#include "planning/catalog/catalog.h"

namespace platefit {

std::string_view platesUsage()
{
    return R"(usage: platefit plates [--json]

Lists the plate catalog, one plate per line: id (what --plate takes; an
article number is taken too), article number (— when the plate has no article
yet), group (straight, L, T/Y/X, curved), number of holes, overall length in
mm, hole pitches in mm (straight plates) or the number of nodes and bars
(shaped plates), description.

  --json   print the catalog as JSON instead: {"plates": [{id, article (null
           when none), group, description, holes [[x, y], ...] (mm, in the
           plate's plane, +x its axis, the origin its centre), nodes [[x, y],
           ...] (junctions without a hole), bars [[i, j], ...] (indices into
           the holes, then the nodes), pitches (straight plates only),
           thickness, ring_outer_diameter, hole_diameter,
           countersink_diameter, bar_width (mm), system, overall_length_mm}]}
)";
}

namespace {

nlohmann::json pointsJson(const std::vector<glm::vec2>& points)
{
    nlohmann::json list = nlohmann::json::array();
    for (const glm::vec2& p : points) {
        list.push_back({shortestDecimal(p.x), shortestDecimal(p.y)});
    }
    return list;
}

nlohmann::json plateJson(const PlateSpec& plate)
{
    nlohmann::json bars = nlohmann::json::array();
    for (const std::array<int, 2>& bar : plate.layout.bars) {
        bars.push_back({bar[0], bar[1]});
    }
    nlohmann::json entry = {
        {"id", plate.id},
        {"article", plate.article ? nlohmann::json(*plate.article) : nlohmann::json(nullptr)},
        {"group", plate.group},
        {"description", plate.description},
        {"holes", pointsJson(plate.layout.holes)},
        {"nodes", pointsJson(plate.layout.nodes)},
        {"bars", bars}};
    if (plate.straight()) {
        nlohmann::json pitches = nlohmann::json::array();
        for (const float pitch : plate.pitches) {
            pitches.push_back(shortestDecimal(pitch));
        }
        entry["pitches"] = pitches;
    }
    entry["thickness"] = shortestDecimal(plate.thickness);
    entry["ring_outer_diameter"] = shortestDecimal(plate.ringOuterDiameter);
    entry["hole_diameter"] = shortestDecimal(plate.holeDiameter);
    entry["countersink_diameter"] = shortestDecimal(plate.countersinkDiameter);
    entry["bar_width"] = shortestDecimal(plate.barWidth);
    entry["system"] = plate.system.name;
    entry["overall_length_mm"] = shortestDecimal(plate.overallLength());
    return entry;
}

// "pitches 6,12,6" for a straight plate, "1 node, 4 bars" for a shaped one.
std::string layoutText(const PlateSpec& plate)
{
    if (!plate.straight()) {
        const std::size_t nodes = plate.layout.nodes.size(), bars = plate.layout.bars.size();
        return (nodes == 0 ? "" : std::to_string(nodes) + (nodes == 1 ? " node, " : " nodes, ")) +
               std::to_string(bars) + (bars == 1 ? " bar" : " bars");
    }
    std::string pitches;
    for (float pitch : plate.pitches) {
        char text[32];
        std::snprintf(text, sizeof text, "%s%g", pitches.empty() ? "" : ",", pitch);
        pitches += text;
    }
    return "pitches " + pitches;
}

// Pads to `width` columns; the dash of a missing article is one column in three bytes.
std::string padded(const std::string& text, std::size_t columns, std::size_t width)
{
    return text + std::string(columns < width ? width - columns : 1, ' ');
}

std::string plateLine(const PlateSpec& plate)
{
    const std::string article = plate.article ? padded(*plate.article, plate.article->size(), 10)
                                              : padded("\xE2\x80\x94", 1, 10); // an em dash
    char numbers[64];
    std::snprintf(numbers, sizeof numbers, "%2d holes %6.1f mm  ", plate.holes(), plate.overallLength());
    return padded(plate.id, plate.id.size(), 10) + article + padded(plate.group, plate.group.size(), 9) +
           numbers + padded(layoutText(plate), layoutText(plate).size(), 18) + plate.description + "\n";
}

} // namespace

int runPlates(std::span<const std::string> words, CliStreams& io)
{
    const OptionSpec options[] = {{"json", false}};
    const auto arguments = Arguments::parse(words, options);
    if (!arguments) {
        return usageError(io, "plates", arguments.error());
    }
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, "plates", ExitBadInput, catalog.error());
    }
    if (arguments->flag("json")) {
        nlohmann::json plates = nlohmann::json::array();
        for (const PlateSpec& plate : catalog->plates()) {
            plates.push_back(plateJson(plate));
        }
        io.out << nlohmann::json{{"plates", plates}}.dump(2) << '\n';
        return ExitOk;
    }
    for (const PlateSpec& plate : catalog->plates()) {
        io.out << plateLine(plate);
    }
    return ExitOk;
}

} // namespace platefit
