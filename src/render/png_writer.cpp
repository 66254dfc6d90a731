// PNG output through stb_image_write (its implementation lives in Debian's libstb).
#include "render/png_writer.h"

#include <stb/stb_image_write.h>

namespace platefit {

Status writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba)
{
    if (width <= 0 || height <= 0 ||
        rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
        return fail("cannot write '" + path.string() + "': the image is not " + std::to_string(width) +
                    " x " + std::to_string(height) + " RGBA pixels");
    }
    if (stbi_write_png(path.string().c_str(), width, height, 4, rgba.data(), width * 4) == 0) {
        return fail("cannot write '" + path.string() + "': the file cannot be created or written");
    }
    return Done{};
}

} // namespace platefit
