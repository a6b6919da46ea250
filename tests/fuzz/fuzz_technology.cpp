// Fuzz target: a technology file, then every resource and energy figure the cost model derives
// from it for the default accelerator's blocks, the memories and the bus. Refusals are
// TechnologyFileError; a figure that is not finite (a coefficient of 0 where it divides), a
// float cast to an integer out of range (UBSan), anything else escaping or a memory error is a
// bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "modules/dma/dma_cost.hpp"
#include "modules/descriptor/descriptor_cost.hpp"
#include "modules/feature_detection/feature_detection_cost.hpp"
#include "modules/gaussian/gaussian_cost.hpp"
#include "modules/line_buffer/line_buffer_cost.hpp"
#include "modules/orientation/orientation_cost.hpp"
#include "modules/resize/resize_cost.hpp"
#include "platform/soc/soc_config.hpp"
#include "tests/fuzz/memory_file.hpp"
#include "tlm/cost_model.hpp"
#include "tlm/memory_costs.hpp"

namespace {

const std::vector<orbvp::HardwareCost>& costs() {
    static const std::vector<orbvp::HardwareCost> c = [] {
        orbvp::ParamSet p;
        orbvp::SocConfig::declare(p);
        const orbvp::AccelConfig a = orbvp::SocConfig::from(p).accel;
        return std::vector<orbvp::HardwareCost>{orbvp::dma_cost(a),
                                                orbvp::resize_cost(a),
                                                orbvp::feature_detection_cost(a),
                                                orbvp::orientation_cost(a),
                                                orbvp::gaussian_cost(a),
                                                orbvp::descriptor_cost(a),
                                                orbvp::line_buffer_cost("line_buffer", 7, a.frame_max_width),
                                                orbvp::onchip_ram_cost("ram", 1 << 20, 8),
                                                orbvp::ddr_cost(),
                                                orbvp::l2_cost(32),
                                                orbvp::axi_cost(8, 3)};
    }();
    return c;
}

void expect_finite(double v) {
    if (!std::isfinite(v)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const orbvp::fuzz::MemoryFile file(data, size);
    try {
        const orbvp::Technology t = orbvp::Technology::load(file.path());
        (void)t.to_json();
        const orbvp::CostModel model(t);
        for (const orbvp::HardwareCost& c : costs()) {
            const orbvp::Resources r = model.resources(c);
            (void)r.to_json();
            expect_finite(model.static_share_w(r));
            expect_finite(model.clocked_pj_per_cycle(c));
            for (const auto& event : c.events) expect_finite(model.event_pj(c, event.first));
        }
    } catch (const orbvp::TechnologyFileError&) {
    }
    return 0;
}
