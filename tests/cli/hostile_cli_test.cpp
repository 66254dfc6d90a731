// Hostile command lines and output paths (issue 11, defects 3, 12, 13, 14, 15):
// numbers outside their documented ranges, a symlink planted where the old
// temporary file went, outputs that are FIFOs or folders, two exports to one
// path at once, and --out naming the plan's own bone.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <sys/stat.h>

#include "cli/cli.h"
#include "cli_runner.h"
#include "planning/bone/detail/bone_hash.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

std::string readAll(const std::filesystem::path& path)
{
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
}

// A sphere of radius 50 and a plan with one plate on its top.
std::filesystem::path spherePlan(const std::filesystem::path& folder,
                                 const std::string& boneName = "sphere.stl")
{
    test::writeMeshFile(test::sphereMesh(50.0f, 5), folder / boneName);
    Plan plan;
    plan.meshPath = folder / boneName;
    plan.meshHash = hashFile(plan.meshPath).value();
    plan.plates.push_back({"M-4138", {0, 0, 50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    return path;
}

std::vector<std::string> placeWords(const std::string& mesh, std::vector<std::string> extra)
{
    std::vector<std::string> words{"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,50"};
    words.insert(words.end(), extra.begin(), extra.end());
    return words;
}

} // namespace

TEST_CASE("defect 3: command-line numbers outside their documented ranges are usage errors")
{
    const auto folder = test::cliFolder("hostile_ranges");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(50.0f, 4), folder / "sphere.stl");
    const struct {
        std::vector<std::string> words;
        const char* says;
    } cases[] = {
        {placeWords(mesh, {"--accuracy", "1e-9"}), "--accuracy must be between 0.1 and 5 mm, not 1e-09"},
        {placeWords(mesh, {"--accuracy", "6"}), "--accuracy must be between 0.1 and 5 mm"},
        {placeWords(mesh, {"--angle", "1e30"}), "--angle must be between"},
        {placeWords(mesh, {"--angle", "inf"}), "--angle: expected a number"},
        {placeWords(mesh, {"--scale", "1e-9"}), "--scale must be between 0.001 and 1000"},
        {{"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,1e5,50"},
         "--center Y must be between -10000 and 10000 mm"},
        {{"convert", "v.nrrd", "--iso", "300", "-o", "x.stl", "--step", "9"},
         "--step must be between 1 and 8, not 9"},
        {{"convert", "v.nrrd", "--iso", "300", "-o", "x.stl", "--step", "4294967297"},
         "--step: expected a whole number"},
        {{"convert", "v.nrrd", "--iso", "1e30", "-o", "x.stl"}, "--iso must be between"},
        {{"bench-volume", "--size", "1e30,4,4"}, "--size X must be between 2 and 2048 voxels"},
    };
    for (const auto& bad : cases) {
        INFO(bad.words[0] << " " << bad.says);
        const auto run = runPlatefit(bad.words);
        CHECK(run.code == ExitUsage);
        CHECK(contains(run.err, bad.says));
    }
    // The bounds are inside.
    const auto fine = runPlatefit(placeWords(mesh, {"--accuracy", "5"}));
    CHECK_MESSAGE(fine.code == ExitOk, fine.err);
    const auto fineLow = runPlatefit(placeWords(mesh, {"--accuracy", "0.1"}));
    CHECK_MESSAGE(fineLow.code == ExitOk, fineLow.err);
}

TEST_CASE("defect 12: a symlink planted at OUT.partial is not followed, and no temporary file is left")
{
    const auto folder = test::cliFolder("hostile_symlink");
    const auto plan = spherePlan(folder);
    const auto victim = folder / "victim.txt";
    std::ofstream(victim) << "precious";
    const auto out = folder / "plates.stl";
    std::filesystem::create_symlink(victim, folder / "plates.stl.partial");
    const auto run = runPlatefit({"export", "--plan", plan.string(), "--out", out.string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(readAll(victim) == "precious");
    CHECK(std::filesystem::is_symlink(folder / "plates.stl.partial"));
    CHECK(loadMesh(out).ok());
    // Only what was there and the output: no temporary file of the write is left.
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        names.insert(entry.path().filename().string());
    }
    CHECK(names ==
          std::set<std::string>{"plan.json", "sphere.stl", "victim.txt", "plates.stl.partial", "plates.stl"});
}

TEST_CASE("defect 13: an output that exists and is not a regular file is refused and left as it is")
{
    const auto folder = test::cliFolder("hostile_targets");
    const auto plan = spherePlan(folder);
    const auto fifo = folder / "pipe.stl";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const auto run = runPlatefit({"export", "--plan", plan.string(), "--out", fifo.string()});
    CHECK(run.code == ExitBadInput);
    CHECK(contains(run.err, "cannot write '" + fifo.string() + "': it is a FIFO"));
    CHECK(std::filesystem::is_fifo(fifo));
    const auto dir = folder / "folder.stl";
    std::filesystem::create_directory(dir);
    const auto intoDir = runPlatefit({"export", "--plan", plan.string(), "--out", dir.string()});
    CHECK(intoDir.code == ExitBadInput);
    CHECK(contains(intoDir.err, "it is a directory"));
    CHECK(std::filesystem::is_directory(dir));
    const auto report = runPlatefit(placeWords((folder / "sphere.stl").string(), {"--json", fifo.string()}));
    CHECK(report.code == ExitBadInput);
    CHECK(std::filesystem::is_fifo(fifo));
}

TEST_CASE("defect 14: two exports to one path at once leave one of the two, whole")
{
    const auto folder = test::cliFolder("hostile_concurrent");
    // Two plans whose plates differ (ASCII and binary files of different sizes).
    const auto first = folder / "one";
    const auto second = folder / "two";
    std::filesystem::create_directories(first);
    std::filesystem::create_directories(second);
    const auto planOne = spherePlan(first);
    const auto planTwo = spherePlan(second);
    const auto out = folder / "plates.stl";
    const auto alone = [&](const std::filesystem::path& plan, bool ascii,
                           const std::filesystem::path& where) {
        std::vector<std::string> words{"export", "--plan", plan.string(), "--out", where.string()};
        if (ascii) {
            words.push_back("--ascii");
        }
        return runPlatefit(words);
    };
    REQUIRE(alone(planOne, true, folder / "ascii.stl").code == ExitOk);
    REQUIRE(alone(planTwo, false, folder / "binary.stl").code == ExitOk);
    const std::string ascii = readAll(folder / "ascii.stl");
    const std::string binary = readAll(folder / "binary.stl");
    REQUIRE(ascii != binary);
    for (int round = 0; round < 5; ++round) {
        test::CliRun a, b;
        std::thread one([&] { a = alone(planOne, true, out); });
        std::thread two([&] { b = alone(planTwo, false, out); });
        one.join();
        two.join();
        CHECK(a.code == ExitOk);
        CHECK(b.code == ExitOk);
        const std::string result = readAll(out);
        CHECK((result == ascii || result == binary));
    }
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) {
        ++files;
    }
    CHECK(files == 5); // one, two, ascii.stl, binary.stl, plates.stl: no temporary file
}

TEST_CASE("defect 15: --out naming the plan's own bone is refused, both paths named, the bone unchanged")
{
    const auto folder = test::cliFolder("hostile_own_bone");
    const auto plan = spherePlan(folder, "bone.stl");
    const auto bone = folder / "bone.stl";
    const std::string before = readAll(bone);
    // The same file by its name, by a relative name with a detour, and through a link.
    std::filesystem::create_symlink(bone, folder / "link.stl");
    for (const auto& out : {bone, folder / "." / "sub" / ".." / "bone.stl", folder / "link.stl"}) {
        std::filesystem::create_directories(folder / "sub");
        INFO(out.string());
        const auto run = runPlatefit({"export", "--plan", plan.string(), "--out", out.string()});
        CHECK(run.code == ExitBadInput);
        CHECK(contains(run.err, "cannot write '" + out.string() + "': it is the bone surface '" +
                                    bone.string() + "'"));
        CHECK(readAll(bone) == before);
    }
    // --separate: a plate file that would be the bone is refused too.
    const auto named = folder / "p_1_M-4138.stl";
    std::filesystem::copy_file(bone, named);
    const auto planOnNamed = folder / "plan_named.json";
    Plan onNamed = loadPlan(plan).value();
    onNamed.meshPath = named;
    REQUIRE(savePlan(onNamed, planOnNamed).ok());
    const auto run = runPlatefit(
        {"export", "--plan", planOnNamed.string(), "--out", (folder / "p.stl").string(), "--separate"});
    CHECK(run.code == ExitBadInput);
    CHECK(contains(run.err, "it is the bone surface"));
    CHECK(readAll(named) == before);
}

TEST_CASE("a bone that is a device or a FIFO is refused with exit 3, never read for ever (its hash too)")
{
    // The bone's hash is read beside the bone itself; both go through the
    // guarded reader, so neither waits on /dev/zero's endless bytes or on a
    // FIFO no one writes to.
    const auto zero = runPlatefit(placeWords("/dev/zero", {}));
    CHECK(zero.code == ExitBadInput);
    CHECK(contains(zero.err, "cannot read '/dev/zero'"));

    const auto folder = test::cliFolder("hostile_bone_fifo");
    const auto fifo = folder / "bone.stl";
    std::filesystem::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const auto placed = runPlatefit(placeWords(fifo.string(), {}));
    CHECK(placed.code == ExitBadInput);
    CHECK(contains(placed.err, "cannot read '" + fifo.string() + "': it is a FIFO"));

    // A plan whose bone is that FIFO.
    Plan plan = loadPlan(spherePlan(folder)).value();
    plan.meshPath = fifo;
    const auto planPath = folder / "fifo_plan.json";
    REQUIRE(savePlan(plan, planPath).ok());
    const auto exported =
        runPlatefit({"export", "--plan", planPath.string(), "--out", (folder / "out.stl").string()});
    CHECK(exported.code == ExitBadInput);
    CHECK(contains(exported.err, "it is a FIFO"));
    CHECK(std::filesystem::is_fifo(fifo));
}
