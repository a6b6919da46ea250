#include "platform/soc/traffic_generator.hpp"

#include <algorithm>
#include <cmath>

#include "tlm/payload.hpp"

namespace orbvp {

const ParamTable<TrafficConfig>& TrafficConfig::params() {
    static const auto table = ParamTable<TrafficConfig>()
                                  .real("traffic.bytes_per_s", &TrafficConfig::bytes_per_s, 0, 0, 1e11, "bytes/s",
                                        "load a background bus master offers (the ARM's other tasks, a GPU, a second "
                                        "camera); 0 = none")
                                  .integer("traffic.burst_bytes", &TrafficConfig::burst_bytes, 64, 4, 4096, "bytes",
                                           "bytes per background burst (64: a cache line)")
                                  .real("traffic.write_fraction", &TrafficConfig::write_fraction, 0.5, 0, 1, "",
                                        "share of the background bursts that are writes")
                                  .integer("traffic.outstanding", &TrafficConfig::outstanding, 4, 1, 64, "bursts",
                                           "background bursts in flight; at most bus.max_outstanding")
                                  .integer("traffic.region_kb", &TrafficConfig::region_kb, 1024, 4, 1 << 20, "KB",
                                           "DDR the background master walks, after the feature records");
    return table;
}

TrafficGenerator::TrafficGenerator(sc_core::sc_module_name name, const TrafficConfig& cfg, TimingStyle style,
                                   std::function<bool()> running)
    : sc_core::sc_module(name),
      master("axi", style),
      axi(master.socket),
      cfg_(cfg),
      running_(std::move(running)),
      data_(std::size_t(cfg.burst_bytes) * std::max(1u, cfg.outstanding), 0x5A) {
    for (unsigned i = 0; i < std::max(1u, cfg.outstanding); ++i)
        slots_.push_back(std::make_unique<tlm::tlm_generic_payload>());
    SC_THREAD(run);
}

void TrafficGenerator::run() {
    if (cfg_.bytes_per_s <= 0) return;
    const sc_core::sc_time interval(cfg_.burst_bytes / cfg_.bytes_per_s, sc_core::SC_SEC);
    const std::uint64_t positions = std::max<std::uint64_t>(1, cfg_.region_bytes() / cfg_.burst_bytes);
    const std::size_t n = slots_.size();
    std::vector<bool> busy(n, false);
    sc_core::sc_time next = sc_core::sc_time_stamp();  // when the offered load asks for the next burst
    for (std::uint64_t k = 0; running_(); ++k) {
        tlm::tlm_generic_payload& gp = *slots_[k % n];
        if (busy[k % n]) {
            next = std::max(next, master.end(gp));  // no free slot: the load falls behind
            busy[k % n] = false;
            if (!gp.is_response_ok()) ++errors_;
        }
        if (next > sc_core::sc_time_stamp()) sc_core::wait(next - sc_core::sc_time_stamp());
        if (!running_()) break;
        // Writes spread evenly: burst k is a write when the running write count steps up.
        const bool write =
            std::floor(double(k + 1) * cfg_.write_fraction) > std::floor(double(k) * cfg_.write_fraction);
        prepare_payload(gp, write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND,
                        cfg_.region_base + (k % positions) * cfg_.burst_bytes,
                        data_.data() + (k % n) * cfg_.burst_bytes, cfg_.burst_bytes);
        master.begin(gp, next);
        busy[k % n] = true;
        ++bursts_;
        next += interval;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (busy[i]) master.end(*slots_[i]);
}

}  // namespace orbvp
