#include "tlm/l2_cache.hpp"

#include <algorithm>
#include <cstring>

namespace orbvp {

const ParamTable<L2Params>& L2Params::params() {
    static const auto table = ParamTable<L2Params>()
                                  .integer("l2.size_kb", &L2Params::size_kb, 512, 16, 8192, "KB",
                                           "L2 cache of the ARM cores the records go to with output.path=l2 (Zynq-7000 "
                                           "TRM UG585: 512 KB, "
                                           "the PL310 L2C-310); the output buffer must fit in it")
                                  .integer("l2.line_bytes", &L2Params::line_bytes, 32, 16, 256, "bytes",
                                           "L2 line length (PL310 L2C-310 TRM: 32-byte lines)")
                                  .real("l2.acp_latency_ns", &L2Params::acp_latency_ns, 60, 0, 10000, "ns",
                                        "ACP write request to its lines written in L2, through the snoop control unit "
                                        "(assumption: about "
                                        "40 cycles of a 667 MHz Cortex-A9 SCU/L2 pipeline; UG585 gives no figure)")
                                  .range(30, 120, "assumption: half to twice the 40-cycle estimate")
                                  .real("l2.read_ns_per_line", &L2Params::read_ns_per_line, 12, 0, 10000, "ns",
                                        "time per 32-byte line the core streams from L2 on a hit (assumption: about 8 "
                                        "cycles of a 667 MHz "
                                        "Cortex-A9 with the L2's line-fill pipelining, some 2.7 GB/s)")
                                  .range(6, 24, "assumption: half to twice the 8-cycle estimate");
    return table;
}

L2Cache::L2Cache(sc_core::sc_module_name name, std::uint64_t base, const L2Params& params, sc_core::sc_time acp_period)
    : sc_core::sc_module(name),
      acp("acp"),
      cpu("cpu"),
      base_(base),
      params_(params),
      acp_period_(acp_period),
      data_(params.size_bytes(), 0),
      valid_((params.size_bytes() + params.line_bytes - 1) / params.line_bytes, false),
      at_(
          "at",
          [this](tlm::tlm_generic_payload& gp) {
              return write(gp, sc_core::sc_time_stamp()) - sc_core::sc_time_stamp();
          },
          [this](int, tlm::tlm_generic_payload& gp, tlm::tlm_phase& ph, sc_core::sc_time& t) {
              return acp->nb_transport_bw(gp, ph, t);
          }) {
    acp.register_b_transport(this, &L2Cache::acp_b_transport);
    acp.register_nb_transport_fw(this, &L2Cache::acp_nb_transport_fw);
    cpu.register_b_transport(this, &L2Cache::cpu_b_transport);
    cpu.register_get_direct_mem_ptr(this, &L2Cache::cpu_get_direct_mem_ptr);
    cpu.register_transport_dbg(this, &L2Cache::cpu_transport_dbg);
    ev_writes_ = activity_.declare("acp_writes");
    ev_bytes_ = activity_.declare("acp_bytes");
    ev_hits_ = activity_.declare("cpu_hits");
    ev_misses_ = activity_.declare("cpu_misses");
}

std::uint64_t L2Cache::lines_held() const { return std::uint64_t(std::count(valid_.begin(), valid_.end(), true)); }

sc_core::sc_time L2Cache::write(tlm::tlm_generic_payload& gp, const sc_core::sc_time& arrival) {
    const std::uint64_t addr = gp.get_address();
    const unsigned len = gp.get_data_length();
    if (!gp.is_write()) {  // the accelerator only writes its results here
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return arrival;
    }
    if (addr < base_ || addr - base_ > data_.size() || len > data_.size() - (addr - base_) ||
        gp.get_byte_enable_ptr() != nullptr || (gp.get_streaming_width() && gp.get_streaming_width() < len)) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return arrival;
    }
    const std::uint64_t off = addr - base_;
    std::memcpy(&data_[off], gp.get_data_ptr(), len);
    for (std::uint64_t l = off / params_.line_bytes; l <= (off + len - 1) / params_.line_bytes; ++l) valid_[l] = true;
    activity_.add(ev_writes_);
    activity_.add(ev_bytes_, len);
    // The ACP takes one data beat a clock; writes follow each other on it, each done the SCU's
    // latency after its last beat.
    acp_free_ = std::max(acp_free_, arrival) + acp_period_ * double((len + params_.acp_bytes - 1) / params_.acp_bytes);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return acp_free_ + sc_core::sc_time(params_.acp_latency_ns, sc_core::SC_NS);
}

void L2Cache::acp_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    delay = write(gp, now + delay) - now;
}

tlm::tlm_sync_enum L2Cache::acp_nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                                sc_core::sc_time& t) {
    return at_.forward(0, gp, phase, t);
}

std::int64_t L2Cache::held(std::uint64_t address, std::uint64_t length) const {
    if (length == 0 || address < base_ || address - base_ >= data_.size() || length > data_.size() - (address - base_))
        return -1;
    const std::uint64_t off = address - base_;
    for (std::uint64_t l = off / params_.line_bytes; l <= (off + length - 1) / params_.line_bytes; ++l)
        if (!valid_[l]) return -1;
    return std::int64_t(off);
}

void L2Cache::cpu_b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const std::int64_t off = held(gp.get_address(), gp.get_data_length());
    if (!gp.is_read() || off < 0 || gp.get_byte_enable_ptr() != nullptr) {
        activity_.add(ev_misses_);
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);  // a miss: the core goes to memory
        return;
    }
    std::memcpy(gp.get_data_ptr(), &data_[std::size_t(off)], gp.get_data_length());
    const std::uint64_t lines = lines_of(gp.get_data_length());
    activity_.add(ev_hits_, lines);
    delay += sc_core::sc_time(params_.read_ns_per_line * double(lines), sc_core::SC_NS);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

bool L2Cache::cpu_get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    // Granted over the run of held lines around the address (read only: the core's writes
    // are not modelled here), denied over the line asked for otherwise.
    const std::uint64_t a = gp.get_address();
    const std::uint64_t line = params_.line_bytes;
    if (held(a, 1) < 0) {
        const std::uint64_t lo = a / line * line;
        dmi.set_start_address(lo);
        dmi.set_end_address(lo + line - 1);
        dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
        activity_.add(ev_misses_);
        return false;
    }
    std::uint64_t first = (a - base_) / line, last = first;
    while (first > 0 && valid_[first - 1]) --first;
    while (last + 1 < valid_.size() && valid_[last + 1]) ++last;
    dmi.set_dmi_ptr(data_.data() + first * line);
    dmi.set_start_address(base_ + first * line);
    dmi.set_end_address(base_ + std::min<std::uint64_t>((last + 1) * line, data_.size()) - 1);
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ);
    dmi.set_read_latency(sc_core::sc_time(params_.read_ns_per_line / double(line), sc_core::SC_NS));
    return true;
}

unsigned L2Cache::cpu_transport_dbg(tlm::tlm_generic_payload& gp) {
    const std::int64_t off = held(gp.get_address(), gp.get_data_length());
    if (off < 0 || !gp.is_read()) return 0;
    std::memcpy(gp.get_data_ptr(), &data_[std::size_t(off)], gp.get_data_length());
    return gp.get_data_length();
}

}  // namespace orbvp
