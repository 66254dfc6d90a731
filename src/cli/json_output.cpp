// Writing a subcommand's JSON, indented by two spaces.
#include "cli/detail/json_output.h"

#include "core/file_io.h"

namespace platefit {

Status writeJsonOutput(const std::string& path, const nlohmann::json& document, CliStreams& io)
{
    if (path == "-") {
        io.out << document.dump(2) << '\n';
        return Done{};
    }
    return writeFileAtomically(path, document.dump(2) + "\n");
}

} // namespace platefit
