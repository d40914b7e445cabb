#include <catch2/catch.hpp>

#include "support.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"

using namespace ib;
namespace fs = std::filesystem;

TEST_CASE("atomic writes leave no temporary files", "[io]") {
    const fs::path dir = test::temp_folder("atomic") / "out";
    make_directories(dir.string());
    write_file_atomic((dir / "a.txt").string(), "hello");
    std::ifstream in(dir / "a.txt");
    std::string s;
    std::getline(in, s);
    CHECK(s == "hello");
    size_t count = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        (void)e;
        ++count;
    }
    CHECK(count == 1);
    fs::remove_all(dir);
}

TEST_CASE("an output set removes its files unless committed", "[io]") {
    const fs::path dir = test::temp_folder("outset") / "out";
    make_directories(dir.string());
    {
        OutputSet out;
        out.write((dir / "1").string(), "x");
        out.write((dir / "2").string(), "y");
        CHECK_FALSE(fs::exists(dir / "2"));  // staged, not yet in place
        CHECK_THROWS_AS(out.write((dir / "missing" / "3").string(), "z"), Error);
    }
    CHECK(fs::is_empty(dir));  // no file, no temporary
    {
        OutputSet out;
        out.write((dir / "kept").string(), "x");
        out.commit();
    }
    CHECK(fs::exists(dir / "kept"));
    fs::remove_all(dir);
}

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST_CASE("a failed run leaves the previous run's files as they were", "[io]") {
    const fs::path dir = test::temp_folder("outset_rerun") / "out";
    make_directories(dir.string());
    {
        OutputSet first;
        first.write((dir / "frame_1").string(), "old 1");
        first.write((dir / "frame_2").string(), "old 2");
        first.commit();
    }
    {
        OutputSet rerun;
        rerun.write((dir / "frame_1").string(), "new 1");
        CHECK_THROWS_AS(rerun.write((dir / "missing" / "frame_2").string(), "new 2"), Error);
    }
    CHECK(slurp(dir / "frame_1") == "old 1");
    CHECK(slurp(dir / "frame_2") == "old 2");
    size_t count = 0;
    for (const auto& e : fs::directory_iterator(dir)) count += e.is_regular_file();
    CHECK(count == 2);
    fs::remove_all(dir);
}

TEST_CASE("devices and FIFOs are written in place, symlinks keep pointing where they did", "[io]") {
    const fs::path dir = test::temp_folder("outset_special") / "out";
    make_directories(dir.string());
    // /dev/null stays a device.
    write_file_atomic("/dev/null", "report");
    CHECK(fs::is_character_file("/dev/null"));
    // A link to a file: the link stays, its target gets the content.
    write_file_atomic((dir / "target.csv").string(), "old");
    fs::create_symlink("target.csv", dir / "link.csv");
    write_file_atomic((dir / "link.csv").string(), "new");
    CHECK(fs::is_symlink(dir / "link.csv"));
    CHECK(slurp(dir / "target.csv") == "new");
    // A folder is refused, not replaced.
    fs::create_directory(dir / "sub");
    CHECK_THROWS_AS(write_file_atomic((dir / "sub").string(), "x"), Error);
    CHECK(fs::is_directory(dir / "sub"));
    fs::remove_all(dir);
}
