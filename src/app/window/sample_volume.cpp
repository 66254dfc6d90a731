#include "app/window/detail/sample_volume.h"

#include <system_error>

namespace platefit {

std::optional<std::filesystem::path> findSampleVolume()
{
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) {
        return std::nullopt;
    }
    for (const char* relative : {PLATEFIT_SAMPLE_INSTALLED, PLATEFIT_SAMPLE_IN_BUILD}) {
        const std::filesystem::path candidate = program.parent_path() / relative;
        if (*relative != '\0' && std::filesystem::is_regular_file(candidate, error)) {
            return candidate.lexically_normal();
        }
    }
    return std::nullopt;
}

} // namespace platefit
