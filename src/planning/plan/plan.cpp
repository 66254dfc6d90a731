// Plans on disk: JSON with a format version, the bone surface's path (relative
// to the plan's folder when the surface lies in or below it) and hash, and the
// plates, and the fracture lines they cross (version 2), each plate named by
// its catalog id and with its compression offset and a shaped plate's dragged
// arm ends (version 3), and the bone's moved fragments (version 3 too, read
// as none before). Reading checks
// every field so a damaged file says what is wrong.
#include "planning/plan/plan.h"

#include <optional>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/number_text.h"
#include "planning/plan/detail/json_fields.h"
#include "planning/plan/detail/plan_fragments.h"

namespace platefit {

namespace {

using nlohmann::json;

constexpr const char* kFormatName = "platefit-plan";

json vec3Json(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

// A bone threshold: a number, or absent for a surface file. Plans written
// before it was a number hold it as text ("2.9", "bone"; "" for none).
Expected<std::optional<float>> readThreshold(const JsonFieldReader& reader, const json& object,
                                             const std::string& where)
{
    const auto it = object.find("iso");
    if (it == object.end() || (it->is_string() && it->get_ref<const std::string&>().empty())) {
        return std::optional<float>();
    }
    Expected<float> number = 0.0f;
    if (it->is_string()) {
        auto parsed = parseThreshold(it->get_ref<const std::string&>());
        if (!parsed) {
            return reader.problem(where, parsed.error());
        }
        number = reader.inRange(*parsed, where, limits::kThreshold);
    } else {
        number = reader.inRange(reader.read<float>(*it, where), where, limits::kThreshold);
    }
    if (!number) {
        return Error{number.error()};
    }
    return std::optional<float>(*number);
}

// The first failure of several reads, or Done.
template <class... T> Status firstProblem(const Expected<T>&... results)
{
    Status status = Done{};
    ((status.ok() && !results.ok() ? (status = Error{results.error()}, 0) : 0), ...);
    return status;
}

Expected<EditedMarker> readMarker(const JsonFieldReader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {s, position}");
    }
    const auto s =
        reader.inRange(reader.get<float>(value, where + ".", "s"), where + ".s", limits::kMarkerArcMm);
    const auto position = reader.inRange(reader.get<glm::vec3>(value, where + ".", "position"),
                                         where + ".position", limits::kCoordinateMm);
    if (Status status = firstProblem(s, position); !status) {
        return Error{status.error()};
    }
    return EditedMarker{*s, *position};
}

Expected<ArmMarker> readArmMarker(const JsonFieldReader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {hole, position}");
    }
    const auto hole = reader.get<int>(value, where + ".", "hole");
    const auto number = hole ? reader.inRange(float(*hole), where + ".hole", limits::kHoleNumber)
                             : Expected<float>(Error{hole.error()});
    const auto position = reader.inRange(reader.get<glm::vec3>(value, where + ".", "position"),
                                         where + ".position", limits::kCoordinateMm);
    if (Status status = firstProblem(number, position); !status) {
        return Error{status.error()};
    }
    return ArmMarker{*hole - 1, *position};
}

// A list of markers read one by one (absent: none).
template <class Marker, class ReadOne>
Status readList(const JsonFieldReader& reader, const json* list, const std::string& where, ReadOne readOne,
                std::vector<Marker>& into)
{
    if (list && !list->is_array()) {
        return reader.problem(where, "must be an array");
    }
    for (std::size_t i = 0; list && i < list->size(); ++i) {
        auto marker = readOne(reader, (*list)[i], where + "[" + std::to_string(i) + "]");
        if (!marker) {
            return Error{marker.error()};
        }
        into.push_back(*marker);
    }
    return Done{};
}

Expected<PlannedPlate> readPlate(const JsonFieldReader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object");
    }
    const std::string prefix = where + ".";
    const PlannedPlate defaults;
    // "plate" since version 3; "article" before (it held the article number, which was the id).
    const char* nameKey = value.contains("plate") || !value.contains("article") ? "plate" : "article";
    const auto id = reader.get<std::string>(value, prefix, nameKey);
    const auto centre = reader.inRange(reader.get<glm::vec3>(value, prefix, "center"), prefix + "center",
                                       limits::kCoordinateMm);
    const auto direction = reader.get<glm::vec3>(value, prefix, "direction");
    const auto method =
        reader.get<std::string>(value, prefix, "method", std::string(methodName(defaults.method)));
    const auto accuracy = reader.inRange(reader.get<float>(value, prefix, "accuracy", defaults.accuracy),
                                         prefix + "accuracy", limits::kAccuracyMm);
    const auto kept = reader.get<bool>(value, prefix, "kept", defaults.kept);
    const auto shift = reader.inRange(reader.get<float>(value, prefix, "shift_mm", defaults.shift),
                                      prefix + "shift_mm", limits::kPlateShiftMm);
    const auto offset = reader.inRange(reader.get<float>(value, prefix, "offset_mm", defaults.offsetMm),
                                       prefix + "offset_mm", limits::kCompressionOffsetMm);
    // Absent markers read as nullptr: the plate has none.
    const auto markers = reader.get<const json*>(value, prefix, "markers", nullptr);
    const auto armMarkers = reader.get<const json*>(value, prefix, "arm_markers", nullptr);
    // Absent: the plate crosses no fracture line (and every version-1 plate).
    const auto across = reader.get<int>(value, prefix, "across", -1);
    if (Status status = firstProblem(id, centre, direction, method, accuracy, kept, shift, offset, markers,
                                     armMarkers, across);
        !status) {
        return Error{status.error()};
    }
    const auto parsedMethod = parseMethod(*method);
    if (!parsedMethod) {
        return reader.problem(prefix + "method", "must be \"walk\" or \"cascade\", not \"" + *method + "\"");
    }
    if (!(glm::length(*direction) > 1e-6f)) {
        return reader.problem(prefix + "direction", "must not be zero");
    }
    if (value.contains("across") && *across < 0) {
        return reader.problem(prefix + "across",
                              "must be a fracture's index (0 or more), not " + std::to_string(*across));
    }
    PlannedPlate plate{*id, *centre, *direction, {}, *parsedMethod, *accuracy, *kept, *shift};
    if (*across >= 0) {
        plate.across = *across;
    }
    plate.offsetMm = *offset;
    if (Status status = readList(reader, *markers, prefix + "markers", readMarker, plate.markers); !status) {
        return Error{status.error()};
    }
    if (Status status =
            readList(reader, *armMarkers, prefix + "arm_markers", readArmMarker, plate.armMarkers);
        !status) {
        return Error{status.error()};
    }
    return plate;
}

Expected<PlannedFracture> readFracture(const JsonFieldReader& reader, const json& value,
                                       const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {points, splits_bone}");
    }
    const auto points = reader.container(value, where + ".", "points", true);
    if (!points) {
        return Error{points.error()};
    }
    if ((*points)->size() > limits::kMaxFracturePoints) {
        return reader.problem(where + ".points", "has " + std::to_string((*points)->size()) +
                                                     " points, more than a line may have (" +
                                                     std::to_string(limits::kMaxFracturePoints) + ")");
    }
    const auto splits = reader.get<bool>(value, where + ".", "splits_bone", false);
    if (!splits) {
        return Error{splits.error()};
    }
    PlannedFracture fracture{{}, *splits};
    for (std::size_t i = 0; i < (*points)->size(); ++i) {
        const std::string at = where + ".points[" + std::to_string(i) + "]";
        auto point = reader.inRange(reader.read<glm::vec3>((**points)[i], at), at, limits::kCoordinateMm);
        if (!point) {
            return Error{point.error()};
        }
        fracture.points.push_back(*point);
    }
    return fracture;
}

// The fracture lines (version 2; none before) and the plates' lines among them.
Status readFractures(const JsonFieldReader& reader, const json& document, Plan& plan)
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

Expected<Plan> readPlan(const JsonFieldReader& reader, const json& document,
                        const std::filesystem::path& folder)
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
    const auto iso = readThreshold(reader, **mesh, "mesh.iso");
    const auto scale =
        reader.inRange(reader.get<float>(**mesh, "mesh.", "scale", 1.0f), "mesh.scale", limits::kScale);
    // Plans written before these fields were built at full resolution, largest piece.
    const auto stepRead = reader.get<int>(**mesh, "mesh.", "step", 1);
    const auto step = stepRead ? reader.inRange(float(*stepRead), "mesh.step", limits::kVoxelStep)
                               : Expected<float>(Error{stepRead.error()});
    const auto allPieces = reader.get<bool>(**mesh, "mesh.", "all_pieces", false);
    // Plans written before the frame was recorded were all read as LPS.
    const auto space = reader.get<std::string>(**mesh, "mesh.", "space", std::string("LPS"));
    const auto plates = reader.container(document, "", "plates", true);
    if (Status status = firstProblem(path, hash, iso, scale, step, allPieces, space, plates); !status) {
        return Error{status.error()};
    }
    const std::optional<SurfaceSpace> parsedSpace = parseSpace(*space);
    if (!parsedSpace) {
        return reader.problem("mesh.space", "must be \"LPS\" or \"RAS\", not " + describeJson(json(*space)));
    }
    Plan plan;
    const std::filesystem::path meshPath(*path);
    plan.meshPath = meshPath.is_relative() ? (folder / meshPath).lexically_normal() : meshPath;
    plan.meshHash = *hash;
    plan.meshIso = *iso;
    plan.meshScale = *scale;
    plan.meshStep = int(*step);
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
    auto fragments = readFragmentPoses(reader, document);
    if (!fragments) {
        return Error{fragments.error()};
    }
    plan.fragments = std::move(*fragments);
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
        json entry = {{"plate", plate.id},
                      {"center", vec3Json(plate.centre)},
                      {"direction", vec3Json(plate.direction)},
                      {"markers", markers},
                      {"method", methodName(plate.method)},
                      {"accuracy", shortestDecimal(plate.accuracy)},
                      {"kept", plate.kept}};
        // Optional, so a plan with no plate slid reads as it did before the field.
        if (plate.shift != 0.0f) {
            entry["shift_mm"] = shortestDecimal(plate.shift);
        }
        if (plate.across) {
            entry["across"] = *plate.across;
        }
        if (plate.offsetMm != 0.0f) {
            entry["offset_mm"] = shortestDecimal(plate.offsetMm);
        }
        if (!plate.armMarkers.empty()) {
            json armMarkers = json::array();
            for (const ArmMarker& marker : plate.armMarkers) {
                armMarkers.push_back({{"hole", marker.hole + 1}, {"position", vec3Json(marker.position)}});
            }
            entry["arm_markers"] = std::move(armMarkers);
        }
        plates.push_back(std::move(entry));
    }
    json fractures = json::array();
    for (const PlannedFracture& fracture : plan.fractures) {
        json points = json::array();
        for (const glm::vec3& point : fracture.points) {
            points.push_back(vec3Json(point));
        }
        json line = {{"points", points}};
        if (fracture.splitsBone) {
            line["splits_bone"] = true;
        }
        fractures.push_back(std::move(line));
    }
    json document = {{"format", kFormatName},
                     {"version", Plan::formatVersion},
                     {"mesh",
                      {{"path", storedMeshPath(plan.meshPath, path)},
                       {"hash", plan.meshHash},
                       {"scale", shortestDecimal(plan.meshScale)},
                       {"step", plan.meshStep},
                       {"all_pieces", plan.meshAllPieces},
                       {"space", spaceName(plan.meshSpace)}}},
                     {"plates", plates},
                     {"fractures", fractures}};
    if (plan.meshIso) {
        document["mesh"]["iso"] = shortestDecimal(*plan.meshIso);
    }
    if (!plan.fragments.empty()) {
        document["fragments"] = fragmentPosesJson(plan.fragments);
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
    std::string text;
    try {
        text = planJson(plan, path).dump(2) + "\n";
    } catch (const json::type_error&) {
        // JSON holds only UTF-8, and a file name may be any bytes: refused, not
        // stored changed (the plan would name another file).
        return fail("cannot write " + quotedPath(path) + ": the bone's path " + quotedPath(plan.meshPath) +
                    " is not valid UTF-8, which a plan cannot hold; rename the file (or its folder) and save "
                    "again");
    }
    return writeFileAtomically(path, text);
}

Expected<Plan> loadPlan(const std::filesystem::path& path)
{
    const auto text = readWholeFile(path, limits::kMaxJsonBytes);
    if (!text) {
        return Error{text.error()};
    }
    Expected<nlohmann::json> document = parseJsonText(*text, "plan " + quotedPath(path));
    if (!document) {
        return Error{document.error()};
    }
    const JsonFieldReader reader("plan " + quotedPath(path));
    const auto folder = std::filesystem::absolute(path).lexically_normal().parent_path();
    return readPlan(reader, *document, folder);
}

} // namespace platefit
