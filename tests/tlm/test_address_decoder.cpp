#define BOOST_TEST_MODULE test_address_decoder
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/interconnect/address_decoder.hpp"
#include "tlm/hex.hpp"
#include "tlm/payload.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// The interconnect's address map on its own: the checks on adding a region, decode hits and
// misses, bursts that cross a region's end, the holes DMI is denied over and the windows a
// target's invalidation is translated to.
using namespace orbvp;

namespace {

// Ranges as text, so that a failing check shows them.
std::string text(const std::pair<std::uint64_t, std::uint64_t>& r) {
    return "[" + hex(r.first) + ", " + hex(r.second) + "]";
}
std::vector<std::string> text(const std::vector<std::pair<std::uint64_t, std::uint64_t>>& rs) {
    std::vector<std::string> out;
    for (const auto& r : rs) out.push_back(text(r));
    return out;
}

// ram at 0x1000 (port 0, with an alias at 0x8000), regs at 0x4000 (port 1).
AddressDecoder map() {
    AddressDecoder d("dec");
    d.add("regs", 0x4000, 0x100, 1);
    d.add("ram", 0x1000, 0x1000, 0);
    d.add("ram_alias", 0x8000, 0x800, 0);
    return d;
}

std::string refusal(AddressDecoder& d, const std::string& name, std::uint64_t base, std::uint64_t size) {
    try {
        d.add(name, base, size, 0);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

const AxiRegion* decode_burst(const AddressDecoder& d, std::uint64_t address, unsigned len, unsigned streaming = 0) {
    unsigned char buf[64] = {};
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, tlm::TLM_READ_COMMAND, address, buf, len);
    if (streaming) gp.set_streaming_width(streaming);
    return d.decode(gp);
}

}  // namespace

BOOST_AUTO_TEST_CASE(regions_are_kept_by_base_address) {
    const AddressDecoder d = map();
    std::vector<std::string> names;
    for (const AxiRegion& r : d.regions()) names.push_back(r.name);
    const std::vector<std::string> want = {"ram", "regs", "ram_alias"};
    BOOST_TEST(names == want, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(overlap_empty_and_wrapping_regions_are_refused) {
    AddressDecoder d = map();
    BOOST_TEST(refusal(d, "late", 0x40FF, 0x10) ==
               "dec: region 'late' [0x40ff, 0x410e] overlaps region 'regs' [0x4000, 0x40ff]");
    BOOST_TEST(refusal(d, "around", 0x0, 0x10000) ==
               "dec: region 'around' [0x0, 0xffff] overlaps region 'ram' [0x1000, 0x1fff]");
    BOOST_TEST(refusal(d, "empty", 0x5000, 0) == "dec: region 'empty' has size 0");
    BOOST_TEST(refusal(d, "wrap", ~0ull - 4, 16) == "dec: region 'wrap' wraps around the 64-bit address space");
    BOOST_TEST(refusal(d, "below", 0x0, 0x1000) == "");   // ends where ram starts
    BOOST_TEST(refusal(d, "top", ~0ull - 15, 16) == "");  // ends at the last address
    BOOST_TEST(d.regions().size() == 5u);
}

BOOST_AUTO_TEST_CASE(decode_hits_every_byte_of_a_region_and_nothing_else) {
    const AddressDecoder d = map();
    BOOST_TEST(d.decode(0x1000)->name == "ram");
    BOOST_TEST(d.decode(0x1FFF)->name == "ram");
    BOOST_TEST(d.decode(0x40FF)->port == 1u);
    BOOST_TEST(d.decode(0x0FFF) == nullptr);
    BOOST_TEST(d.decode(0x2000) == nullptr);
    BOOST_TEST(d.decode(0x4100) == nullptr);
    BOOST_TEST(d.decode(~0ull) == nullptr);
}

BOOST_AUTO_TEST_CASE(a_burst_must_end_inside_its_region) {
    const AddressDecoder d = map();
    BOOST_TEST(decode_burst(d, 0x1FC0, 64)->name == "ram");  // ends on the last byte
    BOOST_TEST(decode_burst(d, 0x1FC4, 64) == nullptr);      // one byte past it
    BOOST_TEST(decode_burst(d, 0x3FFC, 8) == nullptr);       // starts in a hole
    // A streaming burst (a FIFO register) covers only its streaming width.
    BOOST_TEST(decode_burst(d, 0x40FC, 64, 4)->name == "regs");
    BOOST_TEST(decode_burst(d, 0x40FC, 64, 8) == nullptr);
}

BOOST_AUTO_TEST_CASE(hole_is_the_unmapped_range_around_a_miss) {
    const AddressDecoder d = map();
    BOOST_TEST(text(d.hole(0x3000)) == "[0x2000, 0x3fff]");
    BOOST_TEST(text(d.hole(0x10)) == "[0x0, 0xfff]");
    BOOST_TEST(text(d.hole(0x9000)) == "[0x8800, 0xffffffffffffffff]");
    BOOST_TEST(text(AddressDecoder("empty").hole(0x1234)) == "[0x0, 0xffffffffffffffff]");
}

BOOST_AUTO_TEST_CASE(windows_translate_a_target_range_to_every_mapping) {
    const AddressDecoder d = map();
    const std::vector<std::string> both = {"[0x1010, 0x101f]", "[0x8010, 0x801f]"};
    BOOST_TEST(text(d.windows(0, 0x10, 0x1F)) == both, boost::test_tools::per_element());
    const std::vector<std::string> clipped = {"[0x1000, 0x1fff]", "[0x8000, 0x87ff]"};
    BOOST_TEST(text(d.windows(0, 0, ~0ull)) == clipped, boost::test_tools::per_element());
    const std::vector<std::string> beyond_alias = {"[0x1900, 0x19ff]"};
    BOOST_TEST(text(d.windows(0, 0x900, 0x9FF)) == beyond_alias, boost::test_tools::per_element());
    BOOST_TEST(d.windows(1, 0x100, 0x1FF).empty());  // past the end of regs
    BOOST_TEST(d.windows(2, 0, ~0ull).empty());      // a port no region maps
}
