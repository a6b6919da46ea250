// Feature selection (features.selection): the hardware's two-pass rules (a score histogram for
// top_n, per-cell lists for grid) keep exactly what a sort by (score descending, raster order)
// keeps, on made-up candidates full of ties and on real FAST corners; the extractor keeps the
// selected features in raster order with their moments, orientation and descriptors unchanged,
// and raster keeps today's features.
#define BOOST_TEST_MODULE feature_selection
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "modules/feature_detection/feature_selection_kernel.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

const std::string kFrame = "scenarios/frames/tum_fr3_office/1341847980.722988.png";

SelectionConfig selection(FeatureSelection s, int top_n = 500, int cell = 32, int per_cell = 2) {
    SelectionConfig c;
    c.selection = s;
    c.top_n = top_n;
    c.grid_cell_px = cell;
    c.grid_per_cell = per_cell;
    return c;
}

// The N strongest of `ids` (raster order), ties to the earlier: a stable sort by score.
std::vector<int> strongest(std::vector<int> ids, const std::vector<SelectionCandidate>& c, int n) {
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return c[a].score > c[b].score; });
    ids.resize(std::min<std::size_t>(ids.size(), std::size_t(n)));
    std::sort(ids.begin(), ids.end());
    return ids;
}

std::vector<int> by_sort(const std::vector<SelectionCandidate>& c, const SelectionConfig& cfg) {
    std::vector<int> all(c.size());
    std::iota(all.begin(), all.end(), 0);
    if (cfg.selection == FeatureSelection::TopN) return strongest(all, c, cfg.top_n);
    std::map<std::pair<int, int>, std::vector<int>> cells;
    for (int i : all) cells[{c[i].y / cfg.grid_cell_px, c[i].x / cfg.grid_cell_px}].push_back(i);
    std::vector<int> out;
    for (const auto& [cell, ids] : cells) {
        const auto kept = strongest(ids, c, cfg.grid_per_cell);
        out.insert(out.end(), kept.begin(), kept.end());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Raster-ordered candidates with scores from a narrow range (many ties).
std::vector<SelectionCandidate> made_up(unsigned seed, int n, int width, int height) {
    std::mt19937 rng(seed);
    std::vector<SelectionCandidate> c;
    for (int i = 0; i < n; ++i)
        c.push_back({int(rng() % unsigned(width)), int(rng() % unsigned(height)), 20 + int(rng() % 12)});
    std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    return c;
}

std::vector<SelectionCandidate> fast_corners(const GrayImage& img) {
    std::vector<SelectionCandidate> c;
    for (const Corner& k : FastDetector(20).detect(img, 31)) c.push_back({k.x, k.y, k.score});
    return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(top_n_keeps_the_strongest_ties_to_the_earlier) {
    for (unsigned seed = 1; seed <= 20; ++seed)
        for (int n : {1, 7, 100, 999, 1000, 5000}) {
            const auto c = made_up(seed, 1000, 640, 480);
            const auto cfg = selection(FeatureSelection::TopN, n);
            BOOST_TEST_REQUIRE(select_features(c, cfg, 640) == by_sort(c, cfg), "seed " << seed << " N " << n);
        }
}

BOOST_AUTO_TEST_CASE(grid_keeps_each_cells_strongest) {
    for (unsigned seed = 1; seed <= 20; ++seed)
        for (int cell : {8, 30, 32, 100})
            for (int per : {1, 2, 5}) {
                const auto c = made_up(seed, 1500, 533, 400);
                const auto cfg = selection(FeatureSelection::Grid, 500, cell, per);
                BOOST_TEST_REQUIRE(select_features(c, cfg, 533) == by_sort(c, cfg),
                                   "seed " << seed << " cell " << cell << " per " << per);
            }
}

BOOST_AUTO_TEST_CASE(the_same_on_real_corners) {
    const GrayImage img = read_gray(kFrame);
    const auto c = fast_corners(img);
    BOOST_TEST_REQUIRE(c.size() > 1000u);
    for (const auto& cfg : {selection(FeatureSelection::TopN, 300), selection(FeatureSelection::Grid, 0, 32, 2),
                            selection(FeatureSelection::Grid, 0, 48, 3)})
        BOOST_TEST(select_features(c, cfg, img.width) == by_sort(c, cfg));
}

BOOST_AUTO_TEST_CASE(extractor_keeps_the_selected_in_raster_order) {
    const GrayImage frame = read_gray(kFrame);
    const ExtractResult all = OrbExtractor(config_with()).extract(frame);
    const ExtractResult top =
        OrbExtractor(config_with({"features.selection=top_n", "features.top_n=300"})).extract(frame);
    const ExtractResult grid = OrbExtractor(config_with({"features.selection=grid"})).extract(frame);
    for (std::size_t k = 0; k < all.levels.size(); ++k) {
        const auto& full = all.levels[k].features;
        BOOST_TEST(top.levels[k].features.size() == 300u);
        BOOST_TEST(top.levels[k].dropped == all.levels[k].detected - 300);
        BOOST_TEST(grid.levels[k].dropped == all.levels[k].detected - int(grid.levels[k].features.size()));
        int weakest_kept = 1 << 30, strongest_dropped = -1;
        for (const auto* sel : {&top.levels[k].features, &grid.levels[k].features}) {
            std::size_t j = 0;
            for (const Feature& f : *sel) {  // a subsequence of the full list, every field the same
                while (j < full.size() && (full[j].x != f.x || full[j].y != f.y)) ++j;
                BOOST_TEST_REQUIRE(j < full.size());
                BOOST_TEST(full[j].descriptor == f.descriptor);
                BOOST_TEST((full[j].sin_q == f.sin_q && full[j].cos_q == f.cos_q && full[j].m10 == f.m10));
                ++j;
            }
        }
        for (const Feature& f : full) {
            const bool kept = std::any_of(top.levels[k].features.begin(), top.levels[k].features.end(),
                                          [&](const Feature& g) { return g.x == f.x && g.y == f.y; });
            if (kept) weakest_kept = std::min(weakest_kept, f.score);
            else strongest_dropped = std::max(strongest_dropped, f.score);
        }
        BOOST_TEST(weakest_kept >= strongest_dropped);
        // No cell keeps more than its budget, and the grid spreads: more cells than top_n covers.
        std::map<std::pair<int, int>, int> per_cell, top_cells;
        for (const Feature& f : grid.levels[k].features) ++per_cell[{f.y / 32, f.x / 32}];
        for (const Feature& f : top.levels[k].features) ++top_cells[{f.y / 32, f.x / 32}];
        for (const auto& [cell, n] : per_cell) BOOST_TEST(n <= 2);
        BOOST_TEST(per_cell.size() > top_cells.size());
    }
}

BOOST_AUTO_TEST_CASE(raster_is_the_default_and_keeps_every_feature) {
    const GrayImage frame = read_gray(kFrame);
    const ExtractResult a = OrbExtractor(config_with()).extract(frame);
    const ExtractResult b = OrbExtractor(config_with({"features.selection=raster"})).extract(frame);
    BOOST_TEST(config_with().selection.raster());
    BOOST_TEST(a.total_features() == b.total_features());
    BOOST_TEST(a.total_dropped() == 0);
}
