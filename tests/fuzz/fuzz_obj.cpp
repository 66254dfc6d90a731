// Fuzz target: the OBJ parser (bone surfaces and the ring elements' port
// loops), then the cleaning every loaded mesh gets.
#include "fuzz_input.h"
#include "mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::loadMesh(platefit::fuzz::inputFile(data, size, ".obj"));
    return 0;
}
