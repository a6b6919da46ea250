#include "platform/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <tuple>

namespace orbvp {
namespace {

struct Signal {
    std::string name;
    int width;
};

struct Change {  // 16 bytes: a long run has millions
    std::uint64_t tick;
    std::uint32_t signal;
    std::uint32_t value;
};

// VCD identifiers: printable characters '!'..'~', as many as needed.
std::string vcd_id(std::size_t n) {
    std::string id;
    do {
        id += char('!' + n % 94);
        n /= 94;
    } while (n);
    return id;
}

// A 1-bit signal high over the union of `spans` (touching spans merged: no glitch).
void busy(std::vector<Change>& out, std::uint32_t sig, std::vector<TraceSpan> spans) {
    std::sort(spans.begin(), spans.end(), [](const TraceSpan& a, const TraceSpan& b) { return a.start < b.start; });
    for (std::size_t i = 0; i < spans.size();) {
        TraceSpan u = spans[i++];
        while (i < spans.size() && spans[i].start <= u.end) u.end = std::max(u.end, spans[i++].end);
        if (u.end == u.start) continue;
        out.push_back({u.start, sig, 1});
        out.push_back({u.end, sig, 0});
    }
}

std::string timescale(double tick_s) {
    static const char* units[] = {"s", "ms", "us", "ns", "ps", "fs"};
    int u = 0;
    double v = tick_s;
    while (u < 5 && v < 1 - 1e-9) {
        v *= 1000;
        ++u;
    }
    return std::to_string(int(std::lround(v))) + " " + units[u];
}

}  // namespace

void waveform_vcd(std::ostream& out, const TraceRecorder& rec, std::uint64_t end_tick) {
    std::vector<Signal> sig;
    std::vector<Change> ch;
    auto add = [&](const std::string& name, int width) {
        sig.push_back({name, width});
        return std::uint32_t(sig.size() - 1);
    };
    auto edges = [&](const std::string& name, const std::vector<IrqEdge>& e) {
        const std::uint32_t s = add(name, 1);
        for (const IrqEdge& x : e) ch.push_back({x.tick, s, x.level ? 1u : 0u});
    };
    edges("orb_irq", rec.orb_irq());
    edges("camera_irq", rec.camera_irq());
    busy(ch, add("orb_busy", 1), rec.commands());  // the accelerator's BUSY: its commands run back to back
    for (const TraceRecorder::Block& b : rec.blocks()) {
        std::vector<TraceSpan> spans;
        for (const BlockRecord& r : b.records) spans.push_back(r.span);
        busy(ch, add(b.name + "_busy", 1), std::move(spans));
        bool lines = false;
        for (const BlockRecord& r : b.records) lines = lines || r.op == BlockOp::DetectRow || r.op == BlockOp::ShiftRow;
        if (!lines) continue;
        const std::uint32_t s = add(b.name + "_line", 16);
        for (const BlockRecord& r : b.records)
            if (r.op == BlockOp::DetectRow || r.op == BlockOp::ShiftRow) ch.push_back({r.span.start, s, std::uint32_t(r.row)});
    }
    // The held line buffers' HOLD (their shifted lines are detection's and the Gaussian's line
    // counters already).
    for (const TraceRecorder::Block& b : rec.line_buffers()) {
        std::vector<TraceSpan> holds;
        for (const BlockRecord& r : b.records)
            if (r.hold) holds.push_back(r.span);
        if (!holds.empty()) busy(ch, add(b.name + "_hold", 1), std::move(holds));
    }
    for (std::size_t p = 0; p < rec.bus().size(); ++p) {
        std::vector<TraceSpan> spans;
        for (const BusRun& r : rec.bus()[p]) spans.push_back(r.span);
        busy(ch, add("bus_grant_" + (p < rec.initiators().size() ? rec.initiators()[p] : std::to_string(p)), 1), std::move(spans));
    }
    // Time order; at one tick a signal's last change wins (a zero-length pulse is dropped).
    std::stable_sort(ch.begin(), ch.end(), [](const Change& a, const Change& b) {
        return std::tie(a.tick, a.signal) < std::tie(b.tick, b.signal);
    });

    // Written as it goes: the text of a long run is several times the changes' size.
    out << "$version orbvp run $end\n$timescale " << timescale(rec.tick_s()) << " $end\n$scope module soc $end\n";
    for (std::size_t s = 0; s < sig.size(); ++s) {
        std::string name = sig[s].name;
        std::replace(name.begin(), name.end(), '.', '_');
        out << "$var wire " << sig[s].width << " " << vcd_id(s) << " " << name
            << (sig[s].width > 1 ? " [" + std::to_string(sig[s].width - 1) + ":0]" : "") << " $end\n";
    }
    out << "$upscope $end\n$enddefinitions $end\n";
    std::vector<std::uint32_t> value(sig.size(), 0);
    auto emit = [&](std::size_t s, std::uint32_t v) {
        if (sig[s].width == 1) {
            out << (v ? '1' : '0');
        } else {
            std::string bits;
            for (std::uint32_t x = v; x; x >>= 1) bits.insert(bits.begin(), char('0' + (x & 1)));
            out << "b" << (bits.empty() ? std::string("0") : bits) << " ";
        }
        out << vcd_id(s) << "\n";
    };
    out << "#0\n$dumpvars\n";
    for (std::size_t s = 0; s < sig.size(); ++s) emit(s, 0);
    out << "$end\n";
    std::uint64_t now = 0;
    for (std::size_t i = 0; i < ch.size(); ++i) {
        if (i + 1 < ch.size() && ch[i + 1].tick == ch[i].tick && ch[i + 1].signal == ch[i].signal) continue;
        const Change& c = ch[i];
        if (c.value == value[c.signal]) continue;
        if (c.tick != now) {
            out << "#" << c.tick << "\n";
            now = c.tick;
        }
        value[c.signal] = c.value;
        emit(c.signal, c.value);
    }
    if (end_tick > now) out << "#" << end_tick << "\n";
}

}  // namespace orbvp
