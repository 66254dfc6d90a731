// Fuzz target: NRRD/NHDR (attached, or a detached data file the header names).
#include "fuzz_input.h"
#include "volume/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::readNrrd(platefit::fuzz::inputFile(data, size, ".nrrd"));
    return 0;
}
