// Fuzz target: reading a plan (JSON).
#include "fuzz_input.h"
#include "planning/plan/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::loadPlan(platefit::fuzz::inputFile(data, size, ".json"));
    return 0;
}
