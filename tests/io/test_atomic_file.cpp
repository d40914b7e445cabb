#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"

using namespace ib;
namespace fs = std::filesystem;

TEST_CASE("atomic writes leave no temporary files", "[io]") {
    const fs::path dir = fs::temp_directory_path() / "ib_atomic_test";
    fs::remove_all(dir);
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
    const fs::path dir = fs::temp_directory_path() / "ib_outset_test";
    fs::remove_all(dir);
    make_directories(dir.string());
    {
        OutputSet out;
        out.write((dir / "1").string(), "x");
        out.write((dir / "2").string(), "y");
        CHECK(fs::exists(dir / "2"));
        CHECK_THROWS_AS(out.write((dir / "missing" / "3").string(), "z"), Error);
    }
    CHECK_FALSE(fs::exists(dir / "1"));
    CHECK_FALSE(fs::exists(dir / "2"));
    {
        OutputSet out;
        out.write((dir / "kept").string(), "x");
        out.commit();
    }
    CHECK(fs::exists(dir / "kept"));
    fs::remove_all(dir);
}
