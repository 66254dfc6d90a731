// Fuzz target: NIfTI-1 (.nii, and .nii.gz when the bytes are gzip).
#include "fuzz_input.h"
#include "volume/volume.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    (void)platefit::readNifti(platefit::fuzz::inputFile(data, size, ".nii"));
    return 0;
}
