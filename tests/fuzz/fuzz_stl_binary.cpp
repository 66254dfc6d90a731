// Fuzz target: loading an STL (read welded, then cleaned) from arbitrary
// bytes (the seeds are binary STLs).
#include "fuzz_input.h"
#include "mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::loadMesh(platefit::fuzz::inputFile(data, size, ".stl"));
    return 0;
}
