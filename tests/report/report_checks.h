// What the report tests share: a plan written beside its synthetic bone, the
// report run in-process (with the table entry main adds) or as the whole
// program, and reading the Markdown back: a plate's section, a row of its
// table, the rows of its bridge and hole tables, and the PNG beside it (or
// any PNG's bytes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cli/cli_runner.h"
#include "mesh/tri_mesh.h"
#include "planning/plan/plan.h"

namespace platefit::test {

// folder/bone.stl and folder/plan.json (with the bone's hash) holding these
// plates; other names (a bone's may have a folder before it) when given.
std::filesystem::path writePlan(const std::filesystem::path& folder, const TriMesh& bone,
                                const std::vector<PlannedPlate>& plates,
                                const std::string& boneName = "bone.stl",
                                const std::string& planName = "plan.json");
PlannedPlate plannedPlate(const std::string& article, glm::vec3 centre, glm::vec3 direction);

// `platefit report --plan PLAN --out OUT` in this process.
CliRun runReport(const std::filesystem::path& plan, const std::filesystem::path& out);
// The built platefit program with environment assignments before it ("A=1 B=2").
CliRun runProgram(const std::string& environment, const std::vector<std::string>& words);

std::string readText(const std::filesystem::path& path);

// The text of "## Plate N: ..." up to the next plate; empty when there is none.
std::string plateSection(const std::string& markdown, int number);
// The cells of each row of the table whose header starts "| firstHeader |".
std::vector<std::vector<std::string>> tableRows(const std::string& text, const std::string& firstHeader);
// The second cell of the two-column row "| label | value |"; empty when there is none.
std::string rowValue(const std::string& text, const std::string& label);
// The first number in a cell ("6.9°", "0.06 mm", "20 mm or more").
float leadingNumber(const std::string& cell);
// The three numbers of "x, y, z".
glm::vec3 pointIn(const std::string& cell);

struct Png {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; // top row first

    glm::vec3 at(int x, int y) const; // in [0, 1]
};
Png readPng(const std::filesystem::path& path);
Png decodePng(const std::string& bytes); // a PNG file's bytes

} // namespace platefit::test
