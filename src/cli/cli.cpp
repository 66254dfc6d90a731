// Subcommand dispatch (being written).
#include "cli/cli.h"

#include <cstdio>

namespace platefit {

int runCli(int, char**)
{
    std::fputs("usage: platefit <plates|place|export|bench> ...\n", stderr);
    return ExitUsage;
}

} // namespace platefit
