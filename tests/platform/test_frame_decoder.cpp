// The camera's decode-ahead (platform/frames/frame_decoder): frames equal to decoding each file alone,
// in order or not, a repeated file decoded once, a file that stops decoding reported by name,
// and memory that stays a few frames however many frames go by.
#define BOOST_TEST_MODULE test_frame_decoder
#include "tlm/testing/sc_test_main.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>

#include "modules/resize/resize_kernel.hpp"
#include "platform/frames/frame_cache.hpp"
#include "platform/frames/frame_decoder.hpp"
#include "platform/frames/frame_sequence.hpp"
#include "modules/common/image_io.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::FrameDecoder;
using orbvp::GrayImage;

namespace {

std::vector<std::string> bundled(std::size_t n) {
    std::vector<std::string> files;
    for (std::size_t i = 0; i < n; ++i) files.push_back(orbvp::test::bundled_frame(i));
    return files;
}

long peak_rss_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

}  // namespace

// First, while the process's high-water mark is still low: 120 frames scaled to 1280x720 (0.9 MB
// each, 110 MB together: two seconds of a 60 Hz camera) go through the decoder with the peak
// resident size growing by a few frames only.
BOOST_AUTO_TEST_CASE(memory_stays_a_few_frames_over_120_hd_frames) {
    if (orbvp::test::kAddressSanitizer) {
        BOOST_TEST_MESSAGE("skipped: ASan's quarantine keeps freed memory resident");
        return;
    }
    std::vector<std::string> cycled;
    const auto files = bundled(17);
    for (int i = 0; i < 120; ++i) cycled.push_back(files[std::size_t(i) % files.size()]);
    const orbvp::FrameSequence seq(cycled, 1280, 720);
    const long before = peak_rss_kb();
    std::uint64_t sum = 0;  // every frame is used, so none is optimised away
    for (int i = 0; i < seq.size(); ++i) sum += seq.frame(i).pixels[std::size_t(i) * 997 % (1280 * 720)];
    const long grown_kb = peak_rss_kb() - before;
    const long frame_kb = 1280 * 720 / 1024;
    BOOST_TEST_MESSAGE("peak RSS grew " << grown_kb << " KB over 120 frames of " << frame_kb << " KB (sum " << sum
                                        << ")");
    BOOST_TEST(grown_kb < long(FrameDecoder::kAhead + 4) * frame_kb, grown_kb << " KB");
    BOOST_TEST(seq.decode_seconds() > 0.0);
}

BOOST_AUTO_TEST_CASE(frames_equal_each_file_decoded_alone_in_any_order) {
    const auto files = bundled(17);
    FrameDecoder d(files, 640, 480, false);
    d.start(0);
    for (std::size_t i = 0; i < files.size(); ++i)
        BOOST_TEST((d.take(int(i))->pixels == orbvp::load_gray_image(files[i]).pixels), "frame " << i);
    BOOST_TEST(d.decoded() == 17);
    // Backwards and skipping ahead: the decoder restarts where it is asked.
    for (int i : {3, 1, 9, 10, 16, 0})
        BOOST_TEST((d.take(i)->pixels == orbvp::load_gray_image(files[std::size_t(i)]).pixels), "frame " << i);
    BOOST_CHECK_THROW(d.take(17), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(a_repeated_file_is_one_decode_and_resized_frames_match_the_resize_kernel) {
    const auto files = bundled(2);
    FrameDecoder d({files[0], files[0], files[0], files[1]}, 1280, 720, true);
    const auto a = d.take(0), b = d.take(1), c = d.take(2), e = d.take(3);
    BOOST_TEST((a == b && b == c), "the same image");
    BOOST_TEST(d.decoded() == 2);
    const GrayImage src = orbvp::load_gray_image(files[1]);
    const GrayImage up = orbvp::BilinearResizer(640, 480, 1280, 720, orbvp::ResizeRule::LinearExact, 1.0).resize(src);
    BOOST_TEST((e->pixels == up.pixels));
}

BOOST_AUTO_TEST_CASE(a_file_that_no_longer_decodes_is_reported_by_name_and_the_others_still_come) {
    const orbvp::test::ScratchDir tmp("frame_decoder");
    const auto files = bundled(3);
    const std::string gone = tmp / "gone.png";
    fs::copy_file(files[1], gone);
    const orbvp::FrameSequence seq({files[0], gone, files[2]});  // checked while the file is there
    fs::remove(gone);
    BOOST_TEST((seq.frame(0).pixels == orbvp::load_gray_image(files[0]).pixels));
    try {
        seq.frame(1);
        BOOST_ERROR("a missing file decoded");
    } catch (const orbvp::ImageError& e) {
        BOOST_TEST(std::string(e.what()).find(gone + ": no such file") == 0u, e.what());
    }
    BOOST_TEST((seq.frame(2).pixels == orbvp::load_gray_image(files[2]).pixels));
}

// A frame cache gives back what was decoded, resized or not; an entry that is damaged, short or
// of another size, or whose file changed since, is not used (the frame is decoded again and the
// entry rewritten), and a cache that cannot be written only costs the decoding.
BOOST_AUTO_TEST_CASE(a_frame_cache_gives_back_the_decode_and_never_a_stale_or_damaged_entry) {
    const orbvp::test::ScratchDir tmp("frame_cache");
    const std::string file = tmp / "frame.png";
    fs::copy_file(bundled(1)[0], file);
    const orbvp::FrameCache cache(tmp / "cache");
    BOOST_TEST(!cache.load(file, 0, 0));
    {
        FrameDecoder d({file, bundled(2)[1]}, 1280, 720, true, cache);
        d.take(0);
        d.take(1);
    }
    const auto entries = [&] {
        std::vector<fs::path> e;
        for (const auto& f : fs::directory_iterator(tmp / "cache")) e.push_back(f.path());
        return e;
    };
    BOOST_REQUIRE(entries().size() == 2u);  // nothing else: no temporary left behind
    const GrayImage up = orbvp::BilinearResizer(640, 480, 1280, 720, orbvp::ResizeRule::LinearExact, 1.0)
                             .resize(orbvp::load_gray_image(file));
    const auto hit = cache.load(file, 1280, 720);
    BOOST_REQUIRE(hit.has_value());
    BOOST_TEST((hit->pixels == up.pixels));
    BOOST_TEST(!cache.load(file, 0, 0), "another size is another entry");
    BOOST_TEST(cache.store(file, 0, 0, orbvp::load_gray_image(file)));
    BOOST_TEST((cache.load(file, 0, 0)->pixels == orbvp::load_gray_image(file).pixels));
    // Damaged: every entry cut short, then one with a byte too many.
    for (const fs::path& e : entries()) fs::resize_file(e, fs::file_size(e) - 1);
    BOOST_TEST(!cache.load(file, 1280, 720));
    BOOST_TEST(!cache.load(file, 0, 0));
    BOOST_TEST(cache.store(file, 0, 0, orbvp::load_gray_image(file)));
    for (const fs::path& e : entries())
        if (fs::file_size(e) == 640 * 480 + 16) std::ofstream(e, std::ios::binary | std::ios::app) << 'x';
    BOOST_TEST(!cache.load(file, 0, 0));
    // The file changed (another picture under the same name): its old entry is not used.
    BOOST_TEST(cache.store(file, 0, 0, orbvp::load_gray_image(file)));
    fs::copy_file(bundled(3)[2], file, fs::copy_options::overwrite_existing);
    fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(5));
    BOOST_TEST(!cache.load(file, 0, 0));
    FrameDecoder again({file}, 640, 480, false, cache);
    BOOST_TEST((again.take(0)->pixels == orbvp::load_gray_image(bundled(3)[2]).pixels));
    BOOST_TEST((cache.load(file, 0, 0)->pixels == orbvp::load_gray_image(bundled(3)[2]).pixels));
    // A folder that cannot be made: nothing kept, the frame still comes.
    const orbvp::FrameCache nowhere(file + "/cache");
    BOOST_TEST(!nowhere.store(file, 0, 0, orbvp::load_gray_image(file)));
    FrameDecoder uncached({file}, 640, 480, false, nowhere);
    BOOST_TEST((uncached.take(0)->pixels == orbvp::load_gray_image(file).pixels));
}
