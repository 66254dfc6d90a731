// What the report is about: the plan, the bone and how it was read, the date
// and platefit's version, warnings, the plan's fracture lines, and each plate
// in plan order with its numbers and its picture (or, for a plate that could
// not be built, why). report_page.h turns it into what the report says.
// The numbers are the plate report's JSON (planning/plate_report.h), only written, never computed again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"

namespace platefit {

struct ReportPicture {
    std::string png;      // the PNG file's bytes
    std::string fileName; // beside a Markdown report, its file's name; empty in an HTML page
};

struct ReportPlate {
    std::size_t number = 0; // from 1, in plan order
    PlannedPlate planned;
    nlohmann::json report;           // plateReport(planned, geometry)
    const PlateSpec* spec = nullptr; // the catalog's; null for an article it does not list
    std::optional<ReportPicture> picture;
};

// A fragment of the bone the plan moves into place, as the report lists it.
struct ReportFragment {
    std::uint32_t number = 1; // as `platefit fragments` numbers it
    std::size_t triangles = 0;
    double movedMm = 0.0;   // how far its centre moves
    double turnedDeg = 0.0; // how far it turns
    std::optional<double> alignedRmsMm = std::nullopt; // to the mirror, when aligned to it
};

// The bone as the report describes it.
struct ReportBone {
    SurfaceSource source;
    std::size_t triangles = 0;
    std::vector<std::string> notes;    // how it was read: its orientation
    std::vector<std::string> warnings; // what loading found odd
    bool hashKnown = false;            // the plan and the bone both have a hash
    bool changed = false;              // ... and they differ
};

struct ReportDocument {
    std::filesystem::path plan;
    std::string date;    // when the report was written
    std::string version; // platefit's
    ReportBone bone;
    // Worth reading before the numbers: the bone changed since the plan was
    // saved, the plan was moved into LPS, the pictures could not be made.
    std::vector<std::string> warnings;
    std::vector<ReportPlate> plates;
    std::string pictureLegend;             // the caption under every picture
    std::vector<FractureLine> fractures;   // the plan's lines traced on the bone, in plan order
    std::vector<ReportFragment> fragments; // the plan's moved fragments, in plan order
};

} // namespace platefit
