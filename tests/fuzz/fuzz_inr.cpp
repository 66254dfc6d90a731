// Fuzz target: INRIMAGE-4 (.inr, and .inr.gz when the bytes are gzip).
#include "fuzz_input.h"
#include "volume/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::readInr(platefit::fuzz::inputFile(data, size, ".inr"));
    return 0;
}
