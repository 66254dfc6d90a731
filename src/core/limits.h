// Every size, count and range limit platefit puts on what it reads, in one
// place, each with its reason. A file or number past a limit is refused with a
// message that names it; nothing is allocated for it first. The README's
// "Limits" section lists the same table.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/expected.h"

namespace platefit::limits {

// --- Files -----------------------------------------------------------------

// Largest file read (a mesh, a volume or its data file, a plan). A binary STL
// of 4 GB holds 86 million triangles and a CT volume of 4 GB two billion 16-bit
// voxels, far beyond any skull scan; past it a file is a mistake (or
// /dev/zero), and reading it would take the machine's memory.
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t{4} << 30;

// Largest text file read whole as JSON (a plan, a plate catalog, a report):
// a plan of a thousand plates with edited markers is under 1 MB.
inline constexpr std::uint64_t kMaxJsonBytes = std::uint64_t{64} << 20;

// Deepest nesting of arrays and objects in a JSON file. A plan nests 4 deep;
// the limit keeps a hostile file from exhausting the stack of code that walks
// the document recursively.
inline constexpr int kMaxJsonDepth = 64;

// Block size of file writes: an STL is streamed to disk in blocks of this size
// and never built whole in memory.
inline constexpr std::size_t kWriteBlockBytes = std::size_t{1} << 20;

// --- Meshes ----------------------------------------------------------------

// Most corners of one OBJ face: a disc of 0.1 mm segments 2 m across. Debian's
// tinyobjloader keeps a face's corner count in a byte, so platefit counts
// them itself (a 300-gon would otherwise lose corners).
inline constexpr std::size_t kMaxFaceVertices = 65536;

// Work allowed for splitting one face by ear clipping, in point-in-triangle
// tests (about 0.1 s). Its worst case grows with the cube of the corner count;
// past the budget the rest of the face is split as a fan, which is exact for a
// convex face, so a hostile polygon cannot stall the reader.
inline constexpr std::uint64_t kEarClippingBudget = std::uint64_t{1} << 26;

// Most triangles and vertices of a mesh read: positions index with 32 bits.
inline constexpr std::uint64_t kMaxMeshElements = std::uint64_t{1} << 31;

// --- Volumes ---------------------------------------------------------------

// Most voxels along one axis of a CT volume (DICOM images are at most 65535
// wide; a CT has 512 across and a few thousand slices).
inline constexpr std::int64_t kMaxVolumeAxis = 65535;

// Most voxels of a volume: 2^31 floats are 8 GB in memory, a third of the
// machine platefit is built for; a 512 x 512 x 2000 CT is 2^29.
inline constexpr std::uint64_t kMaxVoxels = std::uint64_t{1} << 31;

// Largest text header of a volume file (NRRD, MetaImage, INR): real headers
// are under 4 KB; a header is searched for its end only this far.
inline constexpr std::size_t kMaxVolumeHeaderBytes = std::size_t{1} << 20;

// --- Numbers of a plan and the command line -----------------------------------

// A closed range a number must lie in, with its unit for messages.
struct Range {
    double min;
    double max;
    std::string_view unit; // "mm", or empty
};

// Baseline sample spacing: finer than 0.1 mm is below the mesh's own
// resolution and multiplies the work (1e-9 ran for minutes); coarser than
// 5 mm misses the bone's shape under a 2 mm wide bar.
inline constexpr Range kAccuracyMm{0.1, 5.0, "mm"};

// Any position (a plate's centre, a marker): a skeleton fits in 10 m; past it
// the number is a unit mistake and float arithmetic loses the millimetre.
inline constexpr Range kCoordinateMm{-10000.0, 10000.0, "mm"};

// A plate's angle in degrees: any finite value (it wraps), but bounded so
// float keeps a fraction of a degree.
inline constexpr Range kAngleDeg{-1e6, 1e6, "degrees"};

// A volume's voxel step: 8 already makes a 4 mm surface of a 0.5 mm CT.
inline constexpr Range kVoxelStep{1.0, 8.0, ""};

// The scale applied to a surface: from micrometres (1e3) to metres (1e-3) and back.
inline constexpr Range kScale{1e-3, 1e3, ""};

// A bone threshold: CT values are 16-bit, others (a float volume) rarely
// beyond a million; the bound keeps float exact enough.
inline constexpr Range kThreshold{-1e9, 1e9, ""};

// Arc length of an edited marker along the baseline, mm.
inline constexpr Range kMarkerArcMm{-1000.0, 1000.0, "mm"};

// A plate's hole as the plan and the report number it, from 1: the catalog's
// layouts have at most 32 holes (the longest real plates about 20).
inline constexpr Range kHoleNumber{1.0, 32.0, ""};

// How far a plate is slid along its path (Centre on gap), mm: the longest
// plate is 35 mm and a span at most 10 mm, so a real slide is well within it.
inline constexpr Range kPlateShiftMm{-100.0, 100.0, "mm"};
inline constexpr Range kCompressionOffsetMm{0.0, 2.0, "mm"}; // a plate's compression bend off the bone

// Points of one fracture line (a plan's or --across/--fracture): a point a
// millimetre across a whole skull is a few hundred.
inline constexpr std::size_t kMaxFracturePoints = 1000;

// The parallel plate's distance along the fracture line, either way (--parallel):
// closer than a ring's width the two plates overlap; farther they are not a pair
// (a mandible's body is about 100 mm long).
inline constexpr Range kParallelMm{5.0, 100.0, "mm"};

// A bending template (platefit template): the bone within the margin of a
// plate's footprint, from a rim around it (1 mm) to a model of a whole side of
// the face (30 mm); a base from a sheet that still stands (1 mm) to a block
// that wastes resin (50 mm).
inline constexpr Range kTemplateMarginMm{1.0, 30.0, "mm"};
inline constexpr Range kTemplateBaseMm{1.0, 50.0, "mm"};

// A bone's fragment as the plan, the CLI and the viewer number it, from 1 (the
// largest piece): a CT's speckle can make thousands of pieces, a real fracture
// a handful; a fragment's triangles, as the plan records them to check the
// piece is the same, at most a mesh's.
inline constexpr Range kFragmentNumber{1.0, 1e6, ""};
inline constexpr Range kFragmentTriangles{1.0, 4e9, ""};
// A fragment's turn typed in (reduce --move), degrees each way about an axis.
inline constexpr Range kFragmentTurnDeg{-180.0, 180.0, "degrees"};
// The RMS distance of a fragment aligned to the mirror, as a plan records it.
inline constexpr Range kFragmentRmsMm{0.0, 1000.0, "mm"};

// A plan's format version, and any other count in a plan.
inline constexpr Range kSmallInteger{-1e9, 1e9, ""};

// Points of one traced side of a baseline, and the steps or rays that trace
// it: a 100 mm plate at the finest accuracy (0.1 mm) needs under 20 000, so
// a count past this comes only from a number checked nowhere else; the loops
// stop there instead of overflowing an int or growing without end.
inline constexpr int kMaxTraceSteps = 1 << 16;

// Benchmarks (platefit bench, bench-volume): each subdivision quadruples the
// triangles (6 makes 4096 times as many); runs and threads beyond these only
// wait; a synthetic volume past 2048 along an axis needs 32 GB.
inline constexpr Range kSubdivisions{0.0, 6.0, ""};
inline constexpr Range kRuns{1.0, 1e6, ""};
inline constexpr Range kThreads{0.0, 1024.0, ""};
inline constexpr Range kBenchVolumeAxis{2.0, 2048.0, "voxels"};

// "WHAT must be between MIN and MAX UNIT, not VALUE" when value is not a
// finite number inside range; Done otherwise. `what` names the field or option.
Status checkRange(std::string_view what, double value, const Range& range);

} // namespace platefit::limits
