// PNG output through stb_image_write (its implementation lives in Debian's libstb).
#include "render/png_writer.h"

#include <stb/stb_image_write.h>

#include "core/file_io.h"

namespace platefit {

namespace {

void appendBytes(void* context, void* data, int size)
{
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

} // namespace

Expected<std::string> encodePng(int width, int height, std::span<const std::uint8_t> rgba)
{
    if (width <= 0 || height <= 0 ||
        rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
        return fail("the image is not " + std::to_string(width) + " x " + std::to_string(height) +
                    " RGBA pixels");
    }
    std::string bytes;
    if (stbi_write_png_to_func(appendBytes, &bytes, width, height, 4, rgba.data(), width * 4) == 0) {
        return fail("the image cannot be encoded as PNG");
    }
    return bytes;
}

Status writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba)
{
    auto bytes = encodePng(width, height, rgba);
    if (!bytes) {
        return fail("cannot write '" + path.string() + "': " + bytes.error());
    }
    return writeFileAtomically(path, *bytes);
}

} // namespace platefit
