// Lifetimes (inclusive pass ranges) indexed so that "which stored lifetimes overlap [first, last]?"
// costs about the answers rather than a scan of everything stored. A stored lifetime overlaps the
// query exactly when it contains `first` or starts in (first, last], and the two parts are disjoint:
// - containing `first`: a segment tree over pass indices keeps each lifetime in the O(log passes)
//   nodes that exactly cover it; the nodes on the path from the root to `first` hold exactly the
//   lifetimes containing it, each once;
// - starting in (first, last]: one list per start pass, and a bit per pass saying whether its list
//   is empty, so empty stretches are skipped 64 passes at a time.
// The lists are linked through one arena: an empty index is a few flat arrays, no allocation per node.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace phantom::graph {

class LifetimeIndex {
public:
    // Lifetimes lie within [0, passCount).
    explicit LifetimeIndex(uint32_t passCount) { reset(passCount); }

    // Empty again, for lifetimes within [0, passCount), keeping the storage for the next plan.
    void reset(uint32_t passCount) {
        leaves_ = 1;
        while (leaves_ < passCount) leaves_ *= 2;
        covering_.assign(2 * leaves_, kEnd);
        startingAt_.assign(leaves_, kEnd);
        started_.assign((leaves_ + 63) / 64, 0);
        entries_.clear();
    }

    void insert(uint32_t id, uint32_t first, uint32_t last) {
        // The canonical cover of leaves [first, last], bottom up (the tree's leaves are nodes
        // leaves_ .. 2 * leaves_ - 1, node n's children 2n and 2n + 1).
        for (uint32_t lo = first + leaves_, hi = last + leaves_ + 1; lo < hi; lo /= 2, hi /= 2) {
            if (lo & 1) push(covering_[lo++], id);
            if (hi & 1) push(covering_[--hi], id);
        }
        push(startingAt_[first], id);
        started_[first / 64] |= uint64_t{1} << (first % 64);
    }

    // Calls visit(id) once for every stored lifetime that shares a pass with [first, last].
    template <typename Visit>
    void forEachOverlapping(uint32_t first, uint32_t last, Visit&& visit) const {
        for (uint32_t node = first + leaves_; node >= 1; node /= 2) report(covering_[node], visit);
        for (uint32_t pass = first + 1; pass <= last;) {
            const uint64_t bits = started_[pass / 64] >> (pass % 64);
            if (bits == 0) {
                pass = (pass / 64 + 1) * 64;
                continue;
            }
            pass += static_cast<uint32_t>(std::countr_zero(bits));
            if (pass > last) break;
            report(startingAt_[pass], visit);
            ++pass;
        }
    }

private:
    static constexpr int32_t kEnd = -1;
    struct Entry {
        uint32_t id;
        int32_t next;
    };

    void push(int32_t& head, uint32_t id) {
        entries_.push_back({id, head});
        head = static_cast<int32_t>(entries_.size() - 1);
    }

    template <typename Visit>
    void report(int32_t entry, Visit& visit) const {
        for (; entry != kEnd; entry = entries_[static_cast<size_t>(entry)].next) visit(entries_[static_cast<size_t>(entry)].id);
    }

    uint32_t leaves_ = 1;
    std::vector<int32_t> covering_;    // per tree node: the lifetimes it exactly covers
    std::vector<int32_t> startingAt_;  // per pass: the lifetimes starting there
    std::vector<uint64_t> started_;    // per pass: whether its list is not empty
    std::vector<Entry> entries_;
};

}  // namespace phantom::graph
