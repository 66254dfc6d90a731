// Fuzz target: MetaImage (.mha inline, or the data file ElementDataFile names).
#include "fuzz_input.h"
#include "volume/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::readMetaImage(platefit::fuzz::inputFile(data, size, ".mha"));
    return 0;
}
