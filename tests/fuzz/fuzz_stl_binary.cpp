// Fuzz target: readStl on arbitrary bytes (the seeds are binary STLs).
#include "fuzz_input.h"
#include "geometry/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::readStl(platefit::fuzz::inputFile(data, size, ".stl"));
    return 0;
}
