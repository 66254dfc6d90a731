// Writing templates (see template_files.h).
#include "planning/template/template_files.h"

#include <string>

#include "mesh/mesh_io.h"
#include "planning/pipeline/export_plates.h"

namespace platefit {

std::filesystem::path separateTemplatePath(const std::filesystem::path& out, std::size_t number)
{
    return suffixedPath(out, "_" + std::to_string(number));
}

std::vector<std::filesystem::path> templatePaths(const std::filesystem::path& out, std::size_t count,
                                                 bool separate)
{
    if (!separate) {
        return {out};
    }
    std::vector<std::filesystem::path> paths;
    for (std::size_t i = 0; i < count; ++i) {
        paths.push_back(separateTemplatePath(out, i + 1));
    }
    return paths;
}

Expected<std::vector<std::filesystem::path>> writeTemplates(const std::vector<BendingTemplate>& templates,
                                                            const std::filesystem::path& out, bool separate)
{
    const std::vector<std::filesystem::path> paths = templatePaths(out, templates.size(), separate);
    std::vector<const TriMesh*> shells;
    for (const BendingTemplate& made : templates) {
        shells.push_back(&made.solid.mesh);
    }
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const auto written = separate ? std::span<const TriMesh* const>(&shells[i], 1)
                                      : std::span<const TriMesh* const>(shells);
        if (Status status = writeStl(paths[i], written); !status) {
            return Error{status.error()};
        }
    }
    return paths;
}

} // namespace platefit
