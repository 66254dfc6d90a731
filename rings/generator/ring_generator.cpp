// platefit_ring_generator OUT_DIR: writes ring_end.obj, ring_middle.obj and
// ring_angle.obj for the ring dimensions of the built-in rings/plates.json.
// Run it as `platefit_ring_generator rings` after changing those dimensions;
// a test checks that the committed files equal its output.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "planning/catalog/catalog_rings.h"

using namespace platefit;

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: platefit_ring_generator OUT_DIR\n");
        return 2;
    }
    const std::filesystem::path outDir = argv[1];
    Expected<std::vector<RingFile>> files = generateBuiltinRingFiles();
    if (!files) {
        std::fprintf(stderr, "platefit_ring_generator: %s\n", files.error().c_str());
        return 1;
    }
    for (const RingFile& file : *files) {
        const std::filesystem::path path = outDir / file.name;
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << file.text;
        out.close();
        if (!out) {
            std::fprintf(stderr, "platefit_ring_generator: cannot write '%s'\n", path.string().c_str());
            return 1;
        }
        std::printf("wrote %s\n", path.string().c_str());
    }
    return 0;
}
