#include "planning/plan/detail/plan_fragments.h"

#include <cmath>
#include <optional>
#include <string>

#include "core/limits.h"

namespace platefit {

namespace {

using nlohmann::json;

Expected<Matrix4Rows> readRows(const JsonFieldReader& reader, const json& value, const std::string& where)
{
    if (!value.is_array() || value.size() != 4) {
        return reader.problem(where, "must be 4 rows of 4 numbers, not " + describeJson(value));
    }
    Matrix4Rows rows{};
    for (std::size_t row = 0; row < 4; ++row) {
        const json& numbers = value[row];
        if (!numbers.is_array() || numbers.size() != 4) {
            return reader.problem(where + "[" + std::to_string(row) + "]",
                                  "must be a row of 4 numbers, not " + describeJson(numbers));
        }
        for (std::size_t column = 0; column < 4; ++column) {
            const json& number = numbers[column];
            if (!number.is_number() || !std::isfinite(number.get<double>())) {
                return reader.problem(where + "[" + std::to_string(row) + "][" + std::to_string(column) + "]",
                                      "must be a number, not " + describeJson(number));
            }
            rows[row][column] = number.get<double>();
        }
    }
    return rows;
}

Expected<std::uint32_t> readCount(const JsonFieldReader& reader, const json& object, const std::string& where,
                                  const char* name, const limits::Range& range)
{
    const auto it = object.find(name);
    const std::string field = where + "." + name;
    if (it == object.end()) {
        return reader.problem(field, "is missing");
    }
    if (!it->is_number_integer()) {
        return reader.problem(field, "must be a whole number, not " + describeJson(*it));
    }
    const double value = it->get<double>();
    if (Status inRange = limits::checkRange(field, value, range); !inRange) {
        return reader.problem(field, inRange.error().substr(field.size() + 1));
    }
    return std::uint32_t(value);
}

// An aligned fragment's RMS distance to the mirror: none when it was placed by hand.
Expected<std::optional<double>> readRms(const JsonFieldReader& reader, const json& pose, const std::string& field)
{
    const auto it = pose.find("rmse_mm");
    if (it == pose.end()) {
        return std::optional<double>();
    }
    if (!it->is_number() || !std::isfinite(it->get<double>())) {
        return reader.problem(field, "must be a number, not " + describeJson(*it));
    }
    if (Status inRange = limits::checkRange(field, it->get<double>(), limits::kFragmentRmsMm); !inRange) {
        return reader.problem(field, inRange.error().substr(field.size() + 1));
    }
    return std::optional<double>(it->get<double>());
}

Expected<FragmentPose> readPose(const JsonFieldReader& reader, const json& value, const std::string& where)
{
    if (!value.is_object()) {
        return reader.problem(where, "must be an object {select, transform}");
    }
    const auto select = reader.container(value, where + ".", "select", false);
    if (!select) {
        return Error{select.error()};
    }
    const auto piece = readCount(reader, **select, where + ".select", "piece", limits::kFragmentNumber);
    const auto triangles =
        readCount(reader, **select, where + ".select", "triangles", limits::kFragmentTriangles);
    const auto transform = value.contains("transform")
                               ? readRows(reader, value["transform"], where + ".transform")
                               : Expected<Matrix4Rows>(reader.problem(where + ".transform", "is missing"));
    if (!piece || !triangles || !transform) {
        return Error{!piece ? piece.error() : !triangles ? triangles.error() : transform.error()};
    }
    std::string problem;
    const auto motion = motionOfRows(*transform, problem);
    if (!motion) {
        return reader.problem(where + ".transform", "is not a rigid motion: " + problem);
    }
    const auto rms = readRms(reader, value, where + ".rmse_mm");
    if (!rms) {
        return Error{rms.error()};
    }
    return FragmentPose{*piece, *triangles, *motion, *rms};
}

} // namespace

Expected<std::vector<FragmentPose>> readFragmentPoses(const JsonFieldReader& reader, const json& document)
{
    std::vector<FragmentPose> poses;
    if (!document.contains("fragments")) {
        return poses;
    }
    const auto list = reader.container(document, "", "fragments", true);
    if (!list) {
        return Error{list.error()};
    }
    for (std::size_t i = 0; i < (*list)->size(); ++i) {
        auto pose = readPose(reader, (**list)[i], "fragments[" + std::to_string(i) + "]");
        if (!pose) {
            return Error{pose.error()};
        }
        for (std::size_t j = 0; j < poses.size(); ++j) {
            if (poses[j].number == pose->number) {
                return reader.problem("fragments[" + std::to_string(i) + "]",
                                      "moves piece " + std::to_string(pose->number) + " again (fragments[" +
                                          std::to_string(j) + "] moves it)");
            }
        }
        poses.push_back(*pose);
    }
    return poses;
}

json fragmentPosesJson(const std::vector<FragmentPose>& poses)
{
    json list = json::array();
    for (const FragmentPose& pose : poses) {
        json rows = json::array();
        for (const auto& row : rowsOf(pose.motion)) {
            rows.push_back(json::array({row[0], row[1], row[2], row[3]}));
        }
        json entry = {{"select", {{"piece", pose.number}, {"triangles", pose.triangles}}}, {"transform", rows}};
        if (pose.alignedRmsMm) {
            entry["rmse_mm"] = *pose.alignedRmsMm;
        }
        list.push_back(std::move(entry));
    }
    return list;
}

} // namespace platefit
