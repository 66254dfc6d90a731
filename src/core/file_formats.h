// The one table of the files platefit opens: each format's name, its file
// name endings and its kind. The mesh loader, the volume reader, the viewer's
// open and file browser, the benchmarks and the CLI's help all read it, so a
// format is added in one place. Each kind's loader maps a format to its reader.
#pragma once

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace platefit {

enum class FileKind { Mesh, Volume, Plan };

enum class FileFormatId { Stl, Obj, Nrrd, Nifti, MetaImage, Inr, Dicom, Plan };

struct FileFormat {
    FileFormatId id;
    std::string_view name;                   // "NRRD"
    FileKind kind;
    std::array<std::string_view, 2> endings; // lower case, with the dot: ".nii", ".nii.gz"; "" unused
    bool alsoFolder = false; // a DICOM series: a folder of files, named so in help and messages
};

std::span<const FileFormat> fileFormats();

// The format a file's name ends in (any case), or nullptr. By the name alone:
// a DICOM series is also a folder, which the volume reader recognises.
const FileFormat* formatOfName(const std::filesystem::path& path);

// The endings of one kind's formats that are files, in table order:
// ".nrrd, .nhdr, .nii, ..." (for messages and help texts), with `lastJoin`
// before the last (" or "). Folder formats (DICOM) are named by the caller.
std::string endingsOf(FileKind kind, std::string_view join = ", ", std::string_view lastJoin = ", ");

} // namespace platefit
