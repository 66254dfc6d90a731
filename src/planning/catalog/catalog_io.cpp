// Reading plates.json: the catalog-wide settings (catalog_settings.cpp) and
// its plates, straight (pitches) or shaped (a layout, catalog_layout.cpp),
// each field range-checked with a message naming the file, the plate and the field.
#include "planning/catalog/detail/catalog_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "planning/catalog/detail/catalog_layout.h"
#include "planning/catalog/detail/catalog_settings.h"

namespace platefit {

namespace {

using nlohmann::json;

constexpr const char* kGroups[] = {"straight", "L", "T/Y/X", "curved"};
constexpr std::size_t kMaxIdLength = 40;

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

// An id names files (export --separate writes plates_1_<id>.stl) and is typed
// after --plate: letters, digits, space, '-', '_', '.', '+', not starting
// with a space, '-' or '.'.
bool validId(const std::string& id)
{
    const auto allowed = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == ' ' ||
               c == '-' || c == '_' || c == '.' || c == '+';
    };
    return !id.empty() && id.size() <= kMaxIdLength && std::all_of(id.begin(), id.end(), allowed) &&
           id.front() != ' ' && id.front() != '-' && id.front() != '.' && id.back() != ' ';
}

// The plate's id (its article when it gives none) and its article: a
// vendor's number, or (format 2) null until there is one.
Status readNames(const json& plate, int version, const std::string& where, PlateSpec& spec)
{
    if (!plate.contains("article")) {
        return fail(where + ": missing field 'article' (the vendor's number" +
                    std::string(version >= 2 ? ", or null when there is none yet)" : ")"));
    }
    const json& article = plate["article"];
    if (article.is_string() && !article.get<std::string>().empty()) {
        spec.article = article.get<std::string>();
    } else if (!(article.is_null() && version >= 2)) {
        return fail(where + ": field 'article' must be a non-empty string" +
                    std::string(version >= 2 ? " or null" : ""));
    }
    if (plate.contains("id")) {
        if (!plate["id"].is_string() || plate["id"].get<std::string>().empty()) {
            return fail(where + ": field 'id' must be a non-empty string");
        }
        spec.id = plate["id"].get<std::string>();
    } else if (spec.article) {
        spec.id = *spec.article;
    } else {
        return fail(where + ": a plate whose article is null needs an 'id'");
    }
    if (!validId(spec.id)) {
        return fail(where + ": the id '" + spec.id +
                    "' must be letters, digits, spaces, '-', '_', '.' or '+' " + "(at most " +
                    std::to_string(kMaxIdLength) +
                    ", not starting with a space, '-' or '.'): it names files and is typed after --plate");
    }
    return Done{};
}

Status readGroup(const json& plate, bool straight, const std::string& named, PlateSpec& spec)
{
    if (!plate.contains("group")) {
        if (!straight) {
            return fail(named +
                        ": a shaped plate (holes, bars) needs a 'group': \"L\", \"T/Y/X\" or \"curved\"");
        }
        spec.group = "straight";
        return Done{};
    }
    const json& group = plate["group"];
    const auto known = [&](const char* name) {
        return group.is_string() && group.get<std::string>() == name;
    };
    if (std::none_of(std::begin(kGroups), std::end(kGroups), known)) {
        return fail(named + ": field 'group' must be \"straight\", \"L\", \"T/Y/X\" or \"curved\"");
    }
    spec.group = group.get<std::string>();
    if (straight != (spec.group == "straight")) {
        return fail(named +
                    (straight ? ": a plate with 'pitches' is in group \"straight\", not \""
                              : ": a shaped plate (holes, bars) is not in group \"") +
                    spec.group + "\"");
    }
    return Done{};
}

Status readPitches(const json& plate, const std::string& named, PlateSpec& spec)
{
    const json& pitches = plate["pitches"];
    if (!pitches.is_array() || pitches.empty() || pitches.size() >= std::size_t(kMaxLayoutHoles)) {
        return fail(named + ": field 'pitches' must be a list of 1 to " +
                    std::to_string(kMaxLayoutHoles - 1) + " numbers");
    }
    double length = 0.0;
    for (const json& pitch : pitches) {
        if (!pitch.is_number() || !(pitch.get<double>() > spec.ringOuterDiameter) ||
            !(pitch.get<double>() <= 2.0 * kLayoutCoordinateMm.max)) {
            return fail(named +
                        ": every pitch must be a number larger than the ring outer diameter (and at most " +
                        std::to_string(int(2.0 * kLayoutCoordinateMm.max)) + " mm)");
        }
        length += pitch.get<double>();
        spec.pitches.push_back(pitch.get<float>());
    }
    if (length > 2.0 * kLayoutCoordinateMm.max) {
        return fail(named + ": its pitches add up to more than " +
                    std::to_string(int(2.0 * kLayoutCoordinateMm.max)) + " mm");
    }
    spec.layout = straightLayout(spec.pitches);
    return Done{};
}

Expected<PlateSpec> parsePlate(const json& plate, int version, const std::vector<PlateSystem>& systems,
                               const std::string& where)
{
    if (!plate.is_object()) {
        return fail(where + ": must be an object");
    }
    PlateSpec spec;
    if (Status names = readNames(plate, version, where, spec); !names) {
        return fail(names.error());
    }
    const std::string named = where + " ('" + spec.id + "')";
    if (!plate.contains("description") || !plate["description"].is_string() ||
        plate["description"].get<std::string>().empty()) {
        return fail(named + ": field 'description' must be a non-empty string");
    }
    spec.description = plate["description"].get<std::string>();
    const bool straight = plate.contains("pitches");
    const bool shaped = plate.contains("holes") || plate.contains("nodes") || plate.contains("bars");
    if (straight && shaped) {
        return fail(named + ": has 'pitches' and a layout ('holes', 'nodes', 'bars'); a plate is straight "
                            "(pitches) or shaped (holes, nodes, bars)");
    }
    if (!straight && !shaped) {
        return fail(named + ": needs 'pitches' (a straight plate) or 'holes' and 'bars' (a shaped plate)");
    }
    if (shaped && version < 2) {
        return fail(named + ": a layout (holes, nodes, bars) needs format_version 2; version 1 lists "
                            "straight plates (pitches) only");
    }
    if (Status group = readGroup(plate, straight, named, spec); !group) {
        return fail(group.error());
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
    if (!(spec.holeDiameter < spec.countersinkDiameter && spec.countersinkDiameter < spec.ringOuterDiameter &&
          spec.barWidth < spec.ringOuterDiameter)) {
        return fail(named +
                    ": needs hole < countersink < ring outer diameter and bar width < ring outer diameter");
    }
    if (straight) {
        if (Status pitches = readPitches(plate, named, spec); !pitches) {
            return fail(pitches.error());
        }
    } else {
        Expected<PlateLayout> layout = parseLayout(plate, spec.ringOuterDiameter, spec.barWidth, named);
        if (!layout) {
            return fail(layout.error());
        }
        spec.layout = std::move(*layout);
    }
    Expected<PlateSystem> system = systemOfPlate(plate, systems, named);
    if (!system) {
        return fail(system.error());
    }
    spec.system = std::move(*system);
    return spec;
}

// Every name --plate and plans go by (ids, and articles that are not null)
// names one plate.
Status checkNamesUnique(const std::vector<PlateSpec>& plates, const std::string& where)
{
    const auto number = [](std::size_t i) { return "plate " + std::to_string(i + 1); };
    for (std::size_t j = 0; j < plates.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            const PlateSpec &a = plates[i], &b = plates[j];
            const std::string both = " (" + number(i) + " and " + number(j) + ")";
            if (a.id == b.id) {
                return fail(where + ": id '" + b.id + "' is listed twice" + both);
            }
            if (a.article && a.article == b.article) {
                return fail(where + ": article '" + *b.article + "' is listed twice" + both);
            }
            if (b.article == a.id || a.article == b.id) {
                const std::string name = b.article == a.id ? a.id : b.id;
                return fail(where + ": '" + name + "' is one plate's id and another's article" + both +
                            "; --plate and plans name a plate by either");
            }
        }
    }
    return Done{};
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
    const json& format = document["format_version"];
    const bool known = format.is_number_unsigned()
                           ? format.get<std::uint64_t>() <= std::uint64_t(plateCatalogFormatVersion)
                           : format.get<std::int64_t>() >= 1 &&
                                 format.get<std::int64_t>() <= std::int64_t(plateCatalogFormatVersion);
    if (!known || format.get<std::int64_t>() < oldestPlateCatalogFormatVersion) {
        return fail(where + ": format_version " + format.dump() + " is not supported (this platefit reads " +
                    std::to_string(oldestPlateCatalogFormatVersion) + " to " +
                    std::to_string(plateCatalogFormatVersion) + ")");
    }
    const int version = int(format.get<std::int64_t>());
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
            parsePlate(document["plates"][i], version, *systems, where + ": plate " + std::to_string(i + 1));
        if (!plate) {
            return fail(plate.error());
        }
        plates.push_back(std::move(*plate));
    }
    if (Status unique = checkNamesUnique(plates, where); !unique) {
        return fail(unique.error());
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

} // namespace platefit
