// Plans on disk: JSON with a format version, the bone surface's path (relative
// to the plan's folder when the surface lies in or below it) and hash, and the
// plates, and the fracture lines they cross (version 2). Reading checks every
// field so a damaged file says what is wrong.
#include "planning/plan.h"

#include <charconv>
#include <optional>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "geometry/file_io.h"

namespace platefit {

namespace {

using nlohmann::json;

constexpr const char* kFormatName = "platefit-plan";

json vec3Json(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

// A number the user typed, as the shortest decimal that reads back as the same
// float: a threshold of 2.9 is saved as 2.9, not as 2.9000000953674316.
double typedNumber(float value)
{
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, value);
    double shortest = value;
    std::from_chars(text, written.ptr, shortest);
    return shortest;
}

// Reads fields checking their types; each message names the file and where in
// it the field sits ("plates[1].center").
class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}

    Error problem(const std::string& where, const std::string& what) const
    {
        return fail("plan " + m_file + ": " + where + " " + what);
    }

    // A required field (fallback empty) or an optional one with its default.
    template <class T>
    Expected<T> get(const json& object, const std::string& prefix, const char* name,
                    std::optional<T> fallback = std::nullopt) const
    {
        const auto it = object.find(name);
        if (it == object.end()) {
            if (fallback) {
                return *fallback;
            }
            return problem(prefix + name, "is missing");
        }
        return read<T>(*it, prefix + name);
    }

    template <class T> Expected<T> read(const json& value, const std::string& where) const
    {
        if constexpr (std::is_same_v<T, float>) {
            if (value.is_number()) {
                return value.get<float>();
            }
            return problem(where, "must be a number, not " + value.dump());
        } else if constexpr (std::is_same_v<T, int>) {
            if (value.is_number_integer()) {
                return value.get<int>();
            }
            return problem(where, "must be an integer, not " + value.dump());
        } else if constexpr (std::is_same_v<T, bool>) {
            if (value.is_boolean()) {
                return value.get<bool>();
            }
            return problem(where, "must be true or false, not " + value.dump());
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (value.is_string()) {
                return value.get<std::string>();
            }
            return problem(where, "must be a string, not " + value.dump());
        } else if constexpr (std::is_same_v<T, glm::vec3>) {
            if (value.is_array() && value.size() == 3 && value[0].is_number() && value[1].is_number() &&
                value[2].is_number()) {
                return glm::vec3(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
            }
            return problem(where, "must be an array of 3 numbers, not " + value.dump());
        } else {
            static_assert(std::is_same_v<T, const json*>, "no reader for this type");
            return &value;
        }
    }

    // A bone threshold: a number, or absent for a surface file. Plans written
    // before it was a number hold it as text ("2.9", "bone"; "" for none).
    Expected<std::optional<float>> threshold(const json& object, const std::string& prefix,
                                             const char* name) const
    {
        const auto it = object.find(name);
        if (it == object.end() || (it->is_string() && it->get_ref<const std::string&>().empty())) {
            return std::optional<float>();
        }
        if (it->is_string()) {
            auto parsed = parseThreshold(it->get_ref<const std::string&>());
            if (!parsed) {
                return problem(prefix + name, parsed.error());
            }
            return std::optional<float>(*parsed);
        }
        auto number = read<float>(*it, prefix + name);
        if (!number) {
            return Error{number.error()};
        }
        return std::optional<float>(*number);
    }

    // An object or array field: the json itself, checked for its kind.
    Expected<const json*> container(const json& object, const std::string& prefix, const char* name,
                                    bool array) const
    {
        auto value = get<const json*>(object, prefix, name);
        if (value && (array ? !(*value)->is_array() : !(*value)->is_object())) {
            return problem(prefix + name, array ? "must be an array" : "must be an object");
        }
        return value;
    }

private:
    std::string m_file;
};

// The first failure of several reads, or Done.
template <class... T> Status firstProblem(const Expected<T>&... results)
{
    Status status = Done{};
    ((status.ok() && !results.ok() ? (status = Error{results.error()}, 0) : 0), ...);
    return status;
}

Expected<EditedMarker> readMarker(const Reader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {s, position}");
    }
    const auto s = reader.get<float>(value, where + ".", "s");
    const auto position = reader.get<glm::vec3>(value, where + ".", "position");
    if (Status status = firstProblem(s, position); !status) {
        return Error{status.error()};
    }
    return EditedMarker{*s, *position};
}

Expected<PlannedPlate> readPlate(const Reader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object");
    }
    const std::string prefix = where + ".";
    const PlannedPlate defaults;
    const auto article = reader.get<std::string>(value, prefix, "article");
    const auto center = reader.get<glm::vec3>(value, prefix, "center");
    const auto direction = reader.get<glm::vec3>(value, prefix, "direction");
    const auto method =
        reader.get<std::string>(value, prefix, "method", std::string(methodName(defaults.method)));
    const auto accuracy = reader.get<float>(value, prefix, "accuracy", defaults.accuracy);
    const auto kept = reader.get<bool>(value, prefix, "kept", defaults.kept);
    // Absent markers read as nullptr: the plate has none.
    const auto markers = reader.get<const json*>(value, prefix, "markers", nullptr);
    // Absent: the plate crosses no fracture line (and every version-1 plate).
    const auto across = reader.get<int>(value, prefix, "across", -1);
    if (Status status = firstProblem(article, center, direction, method, accuracy, kept, markers, across);
        !status) {
        return Error{status.error()};
    }
    const auto parsedMethod = parseMethod(*method);
    if (!parsedMethod) {
        return reader.problem(prefix + "method", "must be \"walk\" or \"cascade\", not \"" + *method + "\"");
    }
    if (!(*accuracy > 0.0f)) {
        return reader.problem(prefix + "accuracy", "must be positive");
    }
    if (*markers && !(*markers)->is_array()) {
        return reader.problem(prefix + "markers", "must be an array");
    }
    if (value.contains("across") && *across < 0) {
        return reader.problem(prefix + "across",
                              "must be a fracture's index (0 or more), not " + std::to_string(*across));
    }
    PlannedPlate plate{*article, *center, *direction, {}, *parsedMethod, *accuracy, *kept};
    if (*across >= 0) {
        plate.across = *across;
    }
    for (std::size_t i = 0; *markers && i < (*markers)->size(); ++i) {
        auto marker = readMarker(reader, (**markers)[i], prefix + "markers[" + std::to_string(i) + "]");
        if (!marker) {
            return Error{marker.error()};
        }
        plate.markers.push_back(*marker);
    }
    return plate;
}

Expected<PlannedFracture> readFracture(const Reader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {points}");
    }
    const auto points = reader.container(value, where + ".", "points", true);
    if (!points) {
        return Error{points.error()};
    }
    PlannedFracture fracture;
    for (std::size_t i = 0; i < (*points)->size(); ++i) {
        auto point = reader.read<glm::vec3>((**points)[i], where + ".points[" + std::to_string(i) + "]");
        if (!point) {
            return Error{point.error()};
        }
        fracture.points.push_back(*point);
    }
    return fracture;
}

// The fracture lines (version 2; none before) and the plates' lines among them.
Status readFractures(const Reader& reader, const json& document, Plan& plan)
{
    const json none = json::array();
    const auto fractures = document.contains("fractures") ? reader.container(document, "", "fractures", true)
                                                          : Expected<const json*>(&none);
    if (!fractures) {
        return Error{fractures.error()};
    }
    for (std::size_t i = 0; i < (*fractures)->size(); ++i) {
        auto fracture = readFracture(reader, (**fractures)[i], "fractures[" + std::to_string(i) + "]");
        if (!fracture) {
            return Error{fracture.error()};
        }
        plan.fractures.push_back(std::move(*fracture));
    }
    for (std::size_t i = 0; i < plan.plates.size(); ++i) {
        const std::optional<int>& across = plan.plates[i].across;
        if (across && std::size_t(*across) >= plan.fractures.size()) {
            return reader.problem("plates[" + std::to_string(i) + "].across",
                                  std::to_string(*across) + " names no fracture (the plan has " +
                                      std::to_string(plan.fractures.size()) + ")");
        }
    }
    return Done{};
}

Expected<Plan> readPlan(const Reader& reader, const json& document, const std::filesystem::path& folder)
{
    if (!document.is_object()) {
        return reader.problem("the document", "must be a JSON object");
    }
    const auto version = reader.get<int>(document, "", "version");
    if (!version) {
        return Error{version.error()};
    }
    if (*version > Plan::formatVersion) {
        return reader.problem("version", std::to_string(*version) + " is newer than this platefit reads (" +
                                             std::to_string(Plan::formatVersion) + "): update platefit");
    }
    if (*version < 1) {
        return reader.problem("version", std::to_string(*version) + " is not a valid format version");
    }
    const auto mesh = reader.container(document, "", "mesh", false);
    if (!mesh) {
        return Error{mesh.error()};
    }
    const auto path = reader.get<std::string>(**mesh, "mesh.", "path");
    const auto hash = reader.get<std::string>(**mesh, "mesh.", "hash", std::string());
    const auto iso = reader.threshold(**mesh, "mesh.", "iso");
    const auto scale = reader.get<float>(**mesh, "mesh.", "scale", 1.0f);
    // Plans written before these fields were built at full resolution, largest piece.
    const auto step = reader.get<int>(**mesh, "mesh.", "step", 1);
    const auto allPieces = reader.get<bool>(**mesh, "mesh.", "all_pieces", false);
    // Plans written before the frame was recorded were all read as LPS.
    const auto space = reader.get<std::string>(**mesh, "mesh.", "space", std::string("LPS"));
    const auto plates = reader.container(document, "", "plates", true);
    if (Status status = firstProblem(path, hash, iso, scale, step, allPieces, space, plates); !status) {
        return Error{status.error()};
    }
    const std::optional<SurfaceSpace> parsedSpace = parseSpace(*space);
    if (!parsedSpace) {
        return reader.problem("mesh.space", "must be \"LPS\" or \"RAS\", not \"" + *space + "\"");
    }
    if (!(*scale > 0.0f)) {
        return reader.problem("mesh.scale", "must be positive");
    }
    if (*step < 1) {
        return reader.problem("mesh.step", "must be 1 or more");
    }
    Plan plan;
    const std::filesystem::path meshPath(*path);
    plan.meshPath = meshPath.is_relative() ? (folder / meshPath).lexically_normal() : meshPath;
    plan.meshHash = *hash;
    plan.meshIso = *iso;
    plan.meshScale = *scale;
    plan.meshStep = *step;
    plan.meshAllPieces = *allPieces;
    plan.meshSpace = *parsedSpace;
    plan.frameRecorded = (*mesh)->contains("space");
    for (std::size_t i = 0; i < (*plates)->size(); ++i) {
        auto plate = readPlate(reader, (**plates)[i], "plates[" + std::to_string(i) + "]");
        if (!plate) {
            return Error{plate.error()};
        }
        plan.plates.push_back(*plate);
    }
    if (Status fractures = readFractures(reader, document, plan); !fractures) {
        return Error{fractures.error()};
    }
    return plan;
}

// Relative (forward slashes) when the mesh lies in the plan's folder or below it,
// so a folder holding both can be moved; absolute otherwise.
std::string storedMeshPath(const std::filesystem::path& meshPath, const std::filesystem::path& planPath)
{
    if (meshPath.empty()) {
        return "";
    }
    const auto mesh = std::filesystem::absolute(meshPath).lexically_normal();
    const auto folder = std::filesystem::absolute(planPath).lexically_normal().parent_path();
    const auto relative = mesh.lexically_relative(folder);
    if (!relative.empty() && *relative.begin() != "..") {
        return relative.generic_string();
    }
    return mesh.generic_string();
}

json planJson(const Plan& plan, const std::filesystem::path& path)
{
    json plates = json::array();
    for (const PlannedPlate& plate : plan.plates) {
        json markers = json::array();
        for (const EditedMarker& marker : plate.markers) {
            markers.push_back({{"s", marker.s}, {"position", vec3Json(marker.position)}});
        }
        plates.push_back({{"article", plate.article},
                          {"center", vec3Json(plate.center)},
                          {"direction", vec3Json(plate.direction)},
                          {"markers", markers},
                          {"method", methodName(plate.method)},
                          {"accuracy", typedNumber(plate.accuracy)},
                          {"kept", plate.kept}});
        if (plate.across) {
            plates.back()["across"] = *plate.across;
        }
    }
    json fractures = json::array();
    for (const PlannedFracture& fracture : plan.fractures) {
        json points = json::array();
        for (const glm::vec3& point : fracture.points) {
            points.push_back(vec3Json(point));
        }
        fractures.push_back({{"points", points}});
    }
    json document = {{"format", kFormatName},
                     {"version", Plan::formatVersion},
                     {"mesh",
                      {{"path", storedMeshPath(plan.meshPath, path)},
                       {"hash", plan.meshHash},
                       {"scale", typedNumber(plan.meshScale)},
                       {"step", plan.meshStep},
                       {"all_pieces", plan.meshAllPieces},
                       {"space", spaceName(plan.meshSpace)}}},
                     {"plates", plates},
                     {"fractures", fractures}};
    if (plan.meshIso) {
        document["mesh"]["iso"] = typedNumber(*plan.meshIso);
    }
    return document;
}

} // namespace

SurfaceSource surfaceSourceOf(const Plan& plan)
{
    return {plan.meshPath, plan.meshScale, plan.meshIso, plan.meshStep, plan.meshAllPieces, plan.meshSpace};
}

void recordSurfaceSource(Plan& plan, const SurfaceSource& source, std::string hash)
{
    plan.meshPath = source.path;
    plan.meshHash = std::move(hash);
    plan.meshScale = source.scale;
    plan.meshIso = source.iso;
    plan.meshStep = source.step;
    plan.meshAllPieces = source.allPieces;
    plan.meshSpace = source.space;
}

void recordBone(Plan& plan, const Bone& bone) { recordSurfaceSource(plan, bone.source, bone.hash); }

Status savePlan(const Plan& plan, const std::filesystem::path& path)
{
    return writeFileAtomically(path, planJson(plan, path).dump(2) + "\n");
}

Expected<Plan> loadPlan(const std::filesystem::path& path)
{
    const auto text = readWholeFile(path);
    if (!text) {
        return Error{text.error()};
    }
    json document;
    try {
        document = json::parse(*text);
    } catch (const json::parse_error& error) {
        // The library reports bad input by exception; here it becomes a message.
        return fail("cannot read plan " + quotedPath(path) + ": not valid JSON (at byte " +
                    std::to_string(error.byte) + ")");
    }
    const Reader reader(quotedPath(path));
    const auto folder = std::filesystem::absolute(path).lexically_normal().parent_path();
    return readPlan(reader, document, folder);
}

} // namespace platefit
