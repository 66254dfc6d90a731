// Runs platefit subcommands in-process for the tests, capturing what they print,
// writes synthetic surfaces to files for them to read, and reads positions
// back from their JSON reports.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"

namespace platefit::test {

struct CliRun {
    int code = -1;
    std::string out;
    std::string err;
};

// table: the CLI's own subcommands, or those and the ones main adds (report).
inline CliRun runPlatefit(const std::vector<std::string>& words,
                          std::span<const Subcommand> table = subcommands())
{
    std::ostringstream out;
    std::ostringstream err;
    CliStreams io{out, err};
    const int code = runCommand(words, io, table);
    return {code, out.str(), err.str()};
}

// An empty folder of the build tree for one test's files.
inline std::filesystem::path cliFolder(const std::string& name)
{
    const auto folder = std::filesystem::path(PLATEFIT_TEST_OUTPUT_DIR) / "cli" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline std::string writeMeshFile(const TriMesh& mesh, const std::filesystem::path& path)
{
    if (!writeStl(path, mesh).ok()) {
        throw std::runtime_error("test set-up: cannot write " + path.string());
    }
    return path.string();
}

// A position of a report: [x, y, z].
inline glm::vec3 vec3Of(const nlohmann::json& value)
{
    return {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
}

// The shell checks of the mesh in an STL a command wrote.
inline ShellCheck shellOfFile(const std::filesystem::path& path)
{
    const auto mesh = loadMesh(path);
    if (!mesh) {
        throw std::runtime_error("cannot read " + path.string() + ": " + mesh.error());
    }
    return checkShell(mesh->mesh);
}

inline bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace platefit::test
