#pragma once
// Named activity counters of one block (pixels, RAM reads, bus beats...), the input of the
// energy model. A small vector keeps declaration order stable for reports; blocks have a
// handful of events, so lookup by name is a short linear scan, and hot paths use the index.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace orbvp {

class ActivityCounters {
public:
    struct Entry {
        std::string event;
        std::uint64_t count = 0;
    };

    // Declares an event (idempotent) and returns its index for add(index, n).
    std::size_t declare(const std::string& event) {
        for (std::size_t i = 0; i < entries_.size(); ++i)
            if (entries_[i].event == event) return i;
        entries_.push_back({event, 0});
        return entries_.size() - 1;
    }

    void add(const std::string& event, std::uint64_t n = 1) { entries_[declare(event)].count += n; }
    void add(std::size_t index, std::uint64_t n = 1) { entries_.at(index).count += n; }

    // 0 for an event never declared.
    std::uint64_t get(const std::string& event) const {
        for (const auto& e : entries_)
            if (e.event == event) return e.count;
        return 0;
    }

    bool has(const std::string& event) const {
        for (const auto& e : entries_)
            if (e.event == event) return true;
        return false;
    }

    const std::vector<Entry>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }

    void clear_counts() {
        for (auto& e : entries_) e.count = 0;
    }

    // A copy taken at a frame boundary; diff() against a later state gives the frame's activity.
    ActivityCounters snapshot() const { return *this; }

    // this - earlier, event by event, in this object's order. Counters only grow, so an event
    // smaller now than in `earlier` means someone cleared them in between: an error, not a
    // negative count.
    ActivityCounters diff(const ActivityCounters& earlier) const {
        ActivityCounters out;
        for (const auto& e : entries_) {
            const std::uint64_t before = earlier.get(e.event);
            if (before > e.count)
                throw std::logic_error("activity counter '" + e.event + "' went backwards (" + std::to_string(before) +
                                       " -> " + std::to_string(e.count) + ")");
            out.entries_.push_back({e.event, e.count - before});
        }
        for (const auto& e : earlier.entries_)
            if (!has(e.event))
                throw std::logic_error("activity counter '" + e.event + "' disappeared between snapshots");
        return out;
    }

private:
    std::vector<Entry> entries_;
};

}  // namespace orbvp
