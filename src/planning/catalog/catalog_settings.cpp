// Reading and range-checking the catalog-wide parts of plates.json.
#include "planning/catalog/detail/catalog_settings.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/number_text.h"

namespace platefit {

namespace {

using nlohmann::json;

// A number in [lo, hi]; a missing field keeps `value` as it is.
Status readRanged(const json& object, const char* key, float lo, float hi, float& value,
                  const std::string& where)
{
    if (!object.contains(key)) {
        return Done{};
    }
    const json& field = object[key];
    const double v = field.is_number() ? field.get<double>() : std::nan("");
    if (!(v >= double(lo) && v <= double(hi))) {
        return fail(where + ": field '" + key + "' must be a number from " + numberText(lo) + " to " +
                    numberText(hi) + ", got " + field.dump());
    }
    value = float(v);
    return Done{};
}

// A whole number in [lo, hi]; a missing field keeps `value` as it is.
Status readCount(const json& object, const char* key, int lo, int hi, int& value, const std::string& where)
{
    float read = float(value);
    Status ok = readRanged(object, key, float(lo), float(hi), read, where);
    if (ok && read != std::floor(read)) {
        return fail(where + ": field '" + key + "' must be a whole number, got " + object[key].dump());
    }
    value = int(read);
    return ok;
}

struct Field {
    const char* key;
    float lo;
    float hi;
    float* target;
};

Status readFields(const json& object, std::initializer_list<Field> fields, const std::string& where)
{
    for (const Field& field : fields) {
        if (Status ok = readRanged(object, field.key, field.lo, field.hi, *field.target, where); !ok) {
            return ok;
        }
    }
    return Done{};
}

// The object under `key`, or null when absent; anything else is an error.
Expected<const json*> optionalObject(const json& document, const char* key, const std::string& where)
{
    if (!document.contains(key)) {
        return static_cast<const json*>(nullptr);
    }
    if (!document[key].is_object()) {
        return fail(where + ": field '" + key + "' must be an object");
    }
    return &document[key];
}

Expected<PlateSystem> parseSystem(const json& entry, const std::string& where)
{
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() ||
        entry["name"].get<std::string>().empty()) {
        return fail(where + ": needs a non-empty 'name'");
    }
    PlateSystem system;
    system.name = entry["name"].get<std::string>();
    const std::string named = where + " ('" + system.name + "')";
    if (Status ok = readFields(entry,
                               {{"screw_diameter_mm", 0.5f, 10.0f, &system.screwDiameter},
                                {"min_bend_radius_mm", 0.5f, 50.0f, &system.minBendRadius}},
                               named);
        !ok) {
        return fail(ok.error());
    }
    if (entry.contains("screw_lengths_mm")) {
        const json& lengths = entry["screw_lengths_mm"];
        if (!lengths.is_array() || lengths.empty()) {
            return fail(named + ": field 'screw_lengths_mm' must be a non-empty list of lengths");
        }
        system.screwLengths.clear();
        for (const json& length : lengths) {
            const double v = length.is_number() ? length.get<double>() : std::nan("");
            if (!(v >= 1.0 && v <= 100.0) ||
                (!system.screwLengths.empty() && !(float(v) > system.screwLengths.back()))) {
                return fail(
                    named +
                    ": field 'screw_lengths_mm' must list lengths from 1 to 100 mm in ascending order, "
                    "got " +
                    lengths.dump());
            }
            system.screwLengths.push_back(float(v));
        }
    }
    return system;
}

} // namespace

Expected<CatalogSettings> parseCatalogSettings(const json& document, const std::string& where)
{
    CatalogSettings settings;
    Expected<const json*> path = optionalObject(document, "path", where);
    if (!path) {
        return fail(path.error());
    }
    if (*path) {
        if (Status ok =
                readRanged(**path, "max_span_mm", 0.0f, 50.0f, settings.path.maxSpan, where + ": path");
            !ok) {
            return fail(ok.error());
        }
    }
    Expected<const json*> fit = optionalObject(document, "fit", where);
    if (!fit) {
        return fail(fit.error());
    }
    if (*fit) {
        FitThresholds& t = settings.fit;
        if (Status ok = readFields(**fit,
                                   {{"fits_max_gap_mm", 0.0f, 20.0f, &t.fitsMaxGap},
                                    {"fits_max_bend_deg", 0.0f, 180.0f, &t.fitsMaxBendDeg},
                                    {"fits_max_penetration_mm", 0.0f, 5.0f, &t.fitsMaxPenetration},
                                    {"fail_bend_deg", 0.0f, 180.0f, &t.failBendDeg},
                                    {"fail_penetration_mm", 0.0f, 5.0f, &t.failPenetration},
                                    {"hole_max_gap_mm", 0.0f, 20.0f, &t.holeMaxGap},
                                    {"screw_bone_margin_mm", 0.0f, 5.0f, &t.screwBoneMargin},
                                    {"min_hole_to_fracture_mm", 0.0f, 20.0f, &t.minHoleToFracture}},
                                   where + ": fit");
            !ok) {
            return fail(ok.error());
        }
        if (Status ok = readCount(**fit, "min_screws_per_side", 0, 10, t.minScrewsPerSide, where + ": fit");
            !ok) {
            return fail(ok.error());
        }
        if (t.failBendDeg < t.fitsMaxBendDeg || t.failPenetration < t.fitsMaxPenetration) {
            return fail(where + ": fit: a fail_* limit must be at least its fits_* limit");
        }
    }
    return settings;
}

Expected<std::vector<PlateSystem>> parsePlateSystems(const json& document, const std::string& where)
{
    std::vector<PlateSystem> systems;
    if (!document.contains("systems")) {
        return systems;
    }
    if (!document["systems"].is_array()) {
        return fail(where + ": field 'systems' must be a list");
    }
    for (std::size_t i = 0; i < document["systems"].size(); ++i) {
        Expected<PlateSystem> system =
            parseSystem(document["systems"][i], where + ": system " + std::to_string(i + 1));
        if (!system) {
            return fail(system.error());
        }
        for (const PlateSystem& earlier : systems) {
            if (earlier.name == system->name) {
                return fail(where + ": system '" + system->name + "' is listed twice");
            }
        }
        systems.push_back(std::move(*system));
    }
    return systems;
}

Expected<PlateSystem> systemOfPlate(const json& plate, const std::vector<PlateSystem>& systems,
                                    const std::string& where)
{
    if (!plate.contains("system")) {
        if (systems.size() > 1) {
            return fail(where + ": field 'system' must name one of the catalog's systems");
        }
        return systems.empty() ? PlateSystem{} : systems.front();
    }
    if (plate["system"].is_string()) {
        for (const PlateSystem& system : systems) {
            if (system.name == plate["system"].get<std::string>()) {
                return system;
            }
        }
    }
    return fail(where + ": system " + plate["system"].dump() + " is not among the catalog's systems");
}

} // namespace platefit
