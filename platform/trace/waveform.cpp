#include "platform/trace/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace orbvp {
namespace {

// A scope of trace.vcd: a SystemC module, its signals and its children, in first-seen order.
struct Scope {
    std::string name;
    std::vector<std::uint32_t> signals;  // indices of Waveform's signals
    std::vector<Scope> children;
    Scope& child(const std::string& n) {
        for (Scope& c : children)
            if (c.name == n) return c;
        children.push_back({n, {}, {}});
        return children.back();
    }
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

std::size_t vcd_number(const std::string& id) {
    std::size_t n = 0;
    for (std::size_t i = id.size(); i-- > 0;) n = n * 94 + std::size_t(id[i] - '!');
    return n;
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

void value_text(std::ostream& out, int width, std::uint32_t v) {
    if (width == 1) {
        out << (v ? '1' : '0');
        return;
    }
    std::string bits;
    for (std::uint32_t x = v; x; x >>= 1) bits.insert(bits.begin(), char('0' + (x & 1)));
    out << "b" << (bits.empty() ? std::string("0") : bits) << " ";
}

}  // namespace

Waveform::Waveform(const std::string& path, const TraceRecorder& rec)
    : path_(path), body_path_(path + ".body"), rec_(rec), body_(body_path_, std::ios::binary) {
    if (!body_) throw std::runtime_error(body_path_ + ": cannot write");
    const TraceRecorder::Modules& m = rec.modules();
    orb_irq_ = add_signal(m.accelerator, "irq", 1, true);
    camera_irq_ = add_signal(m.camera, "irq", 1, true);
    orb_busy_ = add_signal(m.accelerator, "busy", 1, true);  // the accelerator's BUSY: its commands run back to back
    for (const TraceRecorder::Block& b : rec.blocks()) {
        block_busy_.push_back(add_signal(b.module, "busy", 1, true));
        block_line_.push_back(add_signal(b.module, "line", 16, false));
    }
    // The held line buffers' HOLD (their shifted lines are detection's and the Gaussian's line
    // counters already).
    for (const TraceRecorder::Block& b : rec.line_buffers()) lb_hold_.push_back(add_signal(b.module, "hold", 1, false));
    for (std::size_t p = 0; p < rec.bus().size(); ++p) bus_signal(p);
}

Waveform::~Waveform() {
    body_.close();
    std::error_code ec;
    std::filesystem::remove(body_path_, ec);  // gone already after finish()
}

std::uint32_t Waveform::add_signal(const std::string& module, const std::string& name, int width, bool declared) {
    Signal s;
    s.module = module;
    s.name = name;
    s.width = width;
    s.declared = declared;
    signals_.push_back(s);
    return std::uint32_t(signals_.size() - 1);
}

// The bus grants are the last signals: an initiator beyond Soc::initiator_names() adds one.
std::uint32_t Waveform::bus_signal(std::size_t p) {
    while (bus_grant_.size() <= p) {
        const std::size_t q = bus_grant_.size();
        bus_grant_.push_back(
            add_signal(rec_.modules().bus,
                       "grant_" + (q < rec_.initiators().size() ? rec_.initiators()[q] : std::to_string(q)), 1, true));
    }
    return bus_grant_[p];
}

// Spans come in start order; touching ones merge (no glitch), a union of no length shows nothing.
void Waveform::busy(std::uint32_t s, const TraceSpan& span) {
    Signal& sig = signals_[s];
    if (sig.open && span.start <= sig.span.end) {
        sig.span.end = std::max(sig.span.end, span.end);
        return;
    }
    if (sig.open) close(sig, s);
    sig.open = true;
    sig.rose = false;
    sig.span = span;
}

void Waveform::close(Signal& sig, std::uint32_t s) {
    sig.open = false;
    if (sig.span.end == sig.span.start) return;
    if (!sig.rose) pending_.push_back({sig.span.start, s, 1});
    pending_.push_back({sig.span.end, s, 0});
}

void Waveform::add(const TraceBatch& batch) {
    const std::uint64_t until = batch.last ? std::numeric_limits<std::uint64_t>::max() : batch.until;
    auto edges = [&](std::uint32_t s, const std::vector<IrqEdge>& e, std::size_t& next) {
        for (; next < e.size() && (batch.last || e[next].tick < until); ++next)
            pending_.push_back({e[next].tick, s, e[next].level ? 1u : 0u});
    };
    edges(orb_irq_, rec_.orb_irq(), orb_edges_);
    edges(camera_irq_, rec_.camera_irq(), camera_edges_);
    const std::vector<TraceSpan>& commands = rec_.commands();
    open_commands_.insert(open_commands_.end(), commands.begin() + std::ptrdiff_t(commands_), commands.end());
    commands_ = commands.size();
    const auto by_start = [](const TraceSpan& a, const TraceSpan& b) { return a.start < b.start; };
    std::stable_sort(open_commands_.begin(), open_commands_.end(), by_start);
    std::size_t n = 0;
    for (; n < open_commands_.size() && (batch.last || open_commands_[n].start < until); ++n)
        busy(orb_busy_, open_commands_[n]);
    open_commands_.erase(open_commands_.begin(), open_commands_.begin() + std::ptrdiff_t(n));
    for (std::size_t b = 0; b < batch.blocks.size(); ++b)
        for (const BlockRecord& r : batch.blocks[b]) {
            busy(block_busy_[b], r.span);
            if (r.op == BlockOp::DetectRow || r.op == BlockOp::ShiftRow) {
                signals_[block_line_[b]].declared = true;
                pending_.push_back({r.span.start, block_line_[b], std::uint32_t(r.row)});
            }
        }
    for (std::size_t b = 0; b < batch.line_buffers.size(); ++b)
        for (const BlockRecord& r : batch.line_buffers[b])
            if (r.hold) {
                signals_[lb_hold_[b]].declared = true;
                busy(lb_hold_[b], r.span);
            }
    for (std::size_t p = 0; p < batch.bus.size(); ++p) {
        const std::uint32_t s = bus_signal(p);
        for (const BusRun& r : batch.bus[p]) busy(s, r.span);
        // A run still growing: high from its start at least to `until`.
        if (batch.bus_open.at(p) != TraceBatch::kNone) busy(s, {batch.bus_open[p], until});
    }
    // A union ending before `until` is complete (later spans start at `until` or after); one
    // reaching it rose before it.
    for (std::uint32_t s = 0; s < signals_.size(); ++s) {
        Signal& sig = signals_[s];
        if (!sig.open) continue;
        if (batch.last || sig.span.end < until) close(sig, s);
        else if (!sig.rose && sig.span.start < until) {
            pending_.push_back({sig.span.start, s, 1});
            sig.rose = true;
        }
    }
    // Time order; at one tick a signal's last change wins (a zero-length pulse is dropped).
    std::stable_sort(pending_.begin(), pending_.end(), [](const Change& a, const Change& b) {
        return std::tie(a.tick, a.signal) < std::tie(b.tick, b.signal);
    });
    std::size_t m = 0;
    while (m < pending_.size() && pending_[m].tick < until) ++m;
    for (std::size_t i = 0; i < m; ++i) {
        if (i + 1 < m && pending_[i + 1].tick == pending_[i].tick && pending_[i + 1].signal == pending_[i].signal)
            continue;
        const Change& c = pending_[i];
        Signal& sig = signals_[c.signal];
        if (c.value == sig.value) continue;
        if (c.tick != now_) {
            body_ << "#" << c.tick << "\n";
            now_ = c.tick;
        }
        sig.value = c.value;
        if (sig.body_id < 0) sig.body_id = body_ids_++;
        value_text(body_, sig.width, c.value);
        body_ << vcd_id(std::size_t(sig.body_id)) << "\n";
    }
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(m));
}

void Waveform::finish(const TraceBatch& last, std::uint64_t end_tick) {
    add(last);
    if (end_tick > now_) body_ << "#" << end_tick << "\n";
    body_.close();
    if (!body_) throw std::runtime_error(body_path_ + ": cannot write");

    std::ofstream out(path_, std::ios::binary);
    out << "$version orbvp run $end\n$timescale " << timescale(rec_.tick_s()) << " $end\n";
    // The module tree, each scope once, in the order its first signal was declared.
    Scope root;
    for (std::uint32_t i = 0; i < signals_.size(); ++i) {
        const Signal& s = signals_[i];
        if (!s.declared) continue;
        Scope* at = &root;
        std::string::size_type from = 0;
        for (;;) {
            const std::string::size_type dot = std::min(s.module.find('.', from), s.module.size());
            at = &at->child(s.module.substr(from, dot - from));
            if (dot == s.module.size()) break;
            from = dot + 1;
        }
        at->signals.push_back(i);
    }
    std::vector<std::string> id_of_body(
        static_cast<std::size_t>(body_ids_));  // the declared identifier of each body identifier
    std::vector<const Signal*> declared;
    const std::function<void(const Scope&)> write_scope = [&](const Scope& sc) {
        for (const std::uint32_t i : sc.signals) {
            const Signal* s = &signals_[i];
            const std::string id = vcd_id(declared.size());
            if (s->body_id >= 0) id_of_body[std::size_t(s->body_id)] = id;
            declared.push_back(s);
            std::string name = s->name;  // an initiator's name may hold a dot, VCD's hierarchy separator
            std::replace(name.begin(), name.end(), '.', '_');
            out << "$var wire " << s->width << " " << id << " " << name
                << (s->width > 1 ? " [" + std::to_string(s->width - 1) + ":0]" : "") << " $end\n";
        }
        for (const Scope& c : sc.children) {
            out << "$scope module " << c.name << " $end\n";
            write_scope(c);
            out << "$upscope $end\n";
        }
    };
    write_scope(root);
    out << "$enddefinitions $end\n#0\n$dumpvars\n";
    for (std::size_t i = 0; i < declared.size(); ++i) {
        value_text(out, declared[i]->width, 0);
        out << vcd_id(i) << "\n";
    }
    out << "$end\n";
    // The body: "#tick", "0id" / "1id", "b<bits> id".
    std::ifstream in(body_path_, std::ios::binary);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            out << line << '\n';
            continue;
        }
        const std::size_t at = line[0] == 'b' ? line.rfind(' ') + 1 : 1;
        out.write(line.data(), std::streamsize(at));
        out << id_of_body.at(vcd_number(line.substr(at))) << '\n';
    }
    in.close();
    std::filesystem::remove(body_path_);
    out.close();
    if (!out) throw std::runtime_error(path_ + ": cannot write");
}

}  // namespace orbvp
