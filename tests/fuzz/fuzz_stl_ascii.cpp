// Fuzz target: loading an STL (read welded, then cleaned) from text that
// starts with "solid" (the ASCII grammar).
#include "fuzz_input.h"
#include "mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::loadMesh(platefit::fuzz::inputFile(data, size, ".stl", "solid fuzz\n"));
    return 0;
}
