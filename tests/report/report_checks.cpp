// The report tests' shared steps (see report_checks.h).
#include "report/report_checks.h"

#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <doctest/doctest.h>
#include <stb_image.h>
#include <sys/wait.h>

#include "planning/bone/detail/bone_hash.h"
#include "report/report_command.h"

namespace platefit::test {

std::filesystem::path writePlan(const std::filesystem::path& folder, const TriMesh& bone,
                                const std::vector<PlannedPlate>& plates, const std::string& boneName,
                                const std::string& planName)
{
    Plan plan;
    plan.meshPath = folder / boneName;
    std::filesystem::create_directories(plan.meshPath.parent_path());
    writeMeshFile(bone, plan.meshPath);
    plan.meshHash = hashFile(plan.meshPath).value();
    plan.plates = plates;
    const auto path = folder / planName;
    REQUIRE(savePlan(plan, path).ok());
    return path;
}

PlannedPlate plannedPlate(const std::string& article, glm::vec3 centre, glm::vec3 direction)
{
    return {article, centre, direction, {}, BaselineMethod::Walk, 1.0f, true};
}

CliRun runReport(const std::filesystem::path& plan, const std::filesystem::path& out)
{
    const std::array table{reportSubcommand()};
    return runPlatefit({"report", "--plan", plan.string(), "--out", out.string()}, table);
}

std::string readText(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

CliRun runProgram(const std::string& environment, const std::vector<std::string>& words)
{
    const auto folder = std::filesystem::path(PLATEFIT_TEST_OUTPUT_DIR) / "report";
    std::filesystem::create_directories(folder);
    std::string command = environment + " '" + std::string(PLATEFIT_PROGRAM) + "'";
    for (const std::string& word : words) {
        command += " '" + word + "'";
    }
    command += " >'" + (folder / "program.out").string() + "' 2>'" + (folder / "program.err").string() + "'";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    return {WEXITSTATUS(status), readText(folder / "program.out"), readText(folder / "program.err")};
}

std::string plateSection(const std::string& markdown, int number)
{
    const std::string title = "## Plate " + std::to_string(number) + ":";
    const std::size_t start = markdown.find(title);
    if (start == std::string::npos) {
        return {};
    }
    const std::size_t end = markdown.find("\n## Plate ", start + title.size());
    return markdown.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

namespace {

std::vector<std::string> cellsOf(const std::string& line)
{
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
        if (line[i] == '|' && line[i - 1] != '\\') {
            const std::size_t first = cell.find_first_not_of(' ');
            cells.push_back(
                first == std::string::npos ? "" : cell.substr(first, cell.find_last_not_of(' ') - first + 1));
            cell.clear();
        } else {
            cell += line[i];
        }
    }
    return cells;
}

} // namespace

std::vector<std::vector<std::string>> tableRows(const std::string& text, const std::string& firstHeader)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(text);
    std::string line;
    bool inTable = false;
    while (std::getline(lines, line)) {
        if (!inTable) {
            if (line.starts_with("| " + firstHeader + " |")) {
                inTable = true;
                std::getline(lines, line); // the alignment row
            }
            continue;
        }
        if (!line.starts_with('|')) {
            break;
        }
        rows.push_back(cellsOf(line));
    }
    return rows;
}

std::string rowValue(const std::string& text, const std::string& label)
{
    const std::size_t start = text.find("\n| " + label + " | ");
    if (start == std::string::npos) {
        return {};
    }
    const std::size_t end = text.find('\n', start + 1);
    const auto cells = cellsOf(text.substr(start + 1, end - start - 1));
    return cells.size() >= 2 ? cells[1] : std::string();
}

float leadingNumber(const std::string& cell)
{
    const std::size_t start = cell.find_first_of("-0123456789");
    REQUIRE_MESSAGE(start != std::string::npos, "no number in '" << cell << "'");
    return std::stof(cell.substr(start));
}

glm::vec3 pointIn(const std::string& cell)
{
    glm::vec3 p{0.0f};
    char comma = 0;
    std::istringstream in(cell);
    in >> p.x >> comma >> p.y >> comma >> p.z;
    REQUIRE_MESSAGE(!in.fail(), "not a point: '" << cell << "'");
    return p;
}

glm::vec3 Png::at(int x, int y) const
{
    const std::size_t i =
        3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return glm::vec3(rgb[i], rgb[i + 1], rgb[i + 2]) / 255.0f;
}

Png readPng(const std::filesystem::path& path)
{
    INFO("reading " << path.string());
    return decodePng(readText(path));
}

Png decodePng(const std::string& bytes)
{
    Png png;
    int channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()),
                              &png.width, &png.height, &channels, 3);
    REQUIRE_MESSAGE(pixels != nullptr, "not a PNG");
    png.rgb.assign(pixels,
                   pixels + 3 * static_cast<std::size_t>(png.width) * static_cast<std::size_t>(png.height));
    stbi_image_free(pixels);
    return png;
}

} // namespace platefit::test
