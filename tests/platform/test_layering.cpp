// platform/'s rooms and the direction of their dependencies. The rooms are the orbvp_room(...)
// calls of platform/CMakeLists.txt, bottom to top; a file of a room may include its own room
// and the rooms below it, never one above, and nothing but the CMake list and the package
// configuration lies at platform/'s top level.
#define BOOST_TEST_MODULE test_layering
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Each room's position, bottom (0) first, as platform/CMakeLists.txt declares them.
std::map<std::string, int> rooms() {
    static const std::regex room(R"(\norbvp_room\((\w+))");
    const std::string cmake = slurp("platform/CMakeLists.txt");
    std::map<std::string, int> order;
    for (std::sregex_iterator it(cmake.begin(), cmake.end(), room), end; it != end; ++it)
        order.emplace((*it)[1].str(), int(order.size()));
    return order;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_file_is_in_a_declared_room) {
    const auto order = rooms();
    BOOST_TEST_REQUIRE(order.size() >= 10u);
    for (const auto& e : fs::directory_iterator("platform")) {
        const std::string name = e.path().filename().string();
        if (e.is_directory())
            BOOST_TEST(order.count(name), "platform/" << name << "/ is no room of platform/CMakeLists.txt");
        else
            BOOST_TEST((name == "CMakeLists.txt" || name == "orbvpConfig.cmake.in"),
                       "platform/" << name << " is in no room");
    }
}

BOOST_AUTO_TEST_CASE(no_room_includes_a_room_above_it) {
    const auto order = rooms();
    static const std::regex include(R"(#include "platform/(\w+)/)");
    int includes = 0;
    for (const auto& [room, position] : order)
        for (const auto& e : fs::directory_iterator(fs::path("platform") / room)) {
            const std::string text = slurp(e.path());
            for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
                const std::string to = (*it)[1].str();
                ++includes;
                BOOST_TEST(order.count(to), e.path().string() << " includes platform/" << to << "/, no room");
                BOOST_TEST((!order.count(to) || order.at(to) <= position),
                           e.path().string()
                               << " (room " << room << ") includes platform/" << to << "/, a room above it");
            }
        }
    BOOST_TEST(includes > 100);
}
