// Fuzz target: reading a plate catalog (plates.json).
#include "fuzz_input.h"
#include "planning/catalog/detail/catalog_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::parsePlates(platefit::fuzz::asText(data, size), "fuzz.json");
    return 0;
}
