// The busy intervals of one RAM1 port, ordered by start cycle (they never overlap, so by end
// too): a sorted vector with a moving front instead of a std::map, because intervals expire
// from the front and a map allocates a node per access (RAM1's largest cost in the profile).
#pragma once
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace orbvp {

class PortCalendar {
public:
    // Forgets the intervals that ended by cycle `now` (nothing can start before it).
    void expire(std::uint64_t now) {
        while (head_ < busy_.size() && busy_[head_].second <= now) ++head_;
        if (head_ > 64 && 2 * head_ > busy_.size()) {  // compact once the dead front dominates
            busy_.erase(busy_.begin(), busy_.begin() + std::ptrdiff_t(head_));
            head_ = 0;
        }
    }
    // Earliest cycle >= t at which the port is free for `length` cycles.
    std::uint64_t first_gap(std::uint64_t t, std::uint64_t length) const {
        std::size_t i = after(t);
        if (i > head_ && busy_[i - 1].second > t) t = busy_[i - 1].second;
        for (; i < busy_.size() && busy_[i].first < t + length; ++i) t = std::max(t, busy_[i].second);
        return t;
    }
    // Books [start, end); a booking at a start already booked replaces it (as a map would).
    void book(std::uint64_t start, std::uint64_t end) {
        const std::size_t i = after(start);
        if (i > head_ && busy_[i - 1].first == start) busy_[i - 1].second = end;
        else busy_.insert(busy_.begin() + std::ptrdiff_t(i), {start, end});
    }

private:
    using Interval = std::pair<std::uint64_t, std::uint64_t>;  // start cycle, end cycle
    // Index of the first live interval starting after t.
    std::size_t after(std::uint64_t t) const {
        // Most accesses come after every booking (one timeline at a time): no search then.
        if (head_ == busy_.size() || busy_.back().first <= t) return busy_.size();
        return std::size_t(std::upper_bound(busy_.begin() + std::ptrdiff_t(head_), busy_.end(), t,
                                            [](std::uint64_t v, const Interval& x) { return v < x.first; }) -
                           busy_.begin());
    }

    std::vector<Interval> busy_;
    std::size_t head_ = 0;  // intervals before it have expired
};

}  // namespace orbvp
