// The CLI's side of the bone: the options that name it (--mesh, --scale, --ras
// for a RAS surface file, and for a CT volume --iso, --step, --all-pieces)
// parsed into a SurfaceSource,
// whose loading is planning's (planning/bone.h); and the load report's
// warnings printed with the option that would answer each.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "planning/bone/bone.h"

namespace platefit {

// The options of the surface source, to append to a subcommand's own.
std::vector<OptionSpec> withSurfaceOptions(std::vector<OptionSpec> options);
// The help text of those options, for a subcommand's usage.
std::string surfaceOptionsHelp();
// --mesh (required), --scale, --ras, --iso, --step, --all-pieces; errors are usage
// errors that name the option ("bone" and "dense-bone" become numbers here).
Expected<SurfaceSource> surfaceSourceFrom(const Arguments& arguments);
// --iso alone, for subcommands that take the volume otherwise.
Expected<float> isoOption(const Arguments& arguments);

// "note: ..." (how the orientation was read) and "warning: ..." lines, the
// warnings with the option that would answer them.
void printLoadWarnings(const LoadReport& report, std::ostream& out);

} // namespace platefit
