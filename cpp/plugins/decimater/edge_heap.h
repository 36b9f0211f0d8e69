#pragma once
// EdgeHeap: an indexed binary min-heap of (priority, id), ties by id. Unlike
// OpenMesh's HeapT (which stores handles and looks each priority up through
// the interface, a cache miss per comparison on 3M edges) it keeps the
// priority in the entry and builds from a filled array in O(n).
#include <cstdint>
#include <vector>

namespace of::decimation {

class EdgeHeap {
public:
    // Empties the heap for ids 0..n-1.
    void reset(size_t n) {
        heap_.clear();
        pos_.assign(n, -1);
    }
    // Adds without ordering; call build() before the first top().
    void append(int id, float prio) {
        pos_[id] = int(heap_.size());
        heap_.push_back({prio, id});
    }
    void build() {
        for (size_t i = heap_.size() / 2; i-- > 0;) down(i);
    }

    bool empty() const { return heap_.empty(); }
    int top() const { return heap_.front().id; }
    bool contains(int id) const { return pos_[id] >= 0; }

    // Inserts id or moves it to its new priority.
    void set(int id, float prio) {
        if (pos_[id] < 0) {
            append(id, prio);
            up(heap_.size() - 1);
            return;
        }
        const size_t i = size_t(pos_[id]);
        const Entry old = heap_[i];
        heap_[i].prio = prio;
        if (less({prio, id}, old)) up(i);
        else down(i);
    }
    void remove(int id) {
        const int p = pos_[id];
        if (p < 0) return;
        const size_t i = size_t(p);
        pos_[id] = -1;
        const Entry last = heap_.back();
        heap_.pop_back();
        if (i == heap_.size()) return;
        heap_[i] = last;
        pos_[last.id] = int(i);
        if (i > 0 && less(last, heap_[(i - 1) / 2])) up(i);
        else down(i);
    }
    void pop() { remove(top()); }

private:
    struct Entry {
        float prio;
        int id;
    };
    static bool less(const Entry& a, const Entry& b) { return a.prio < b.prio || (a.prio == b.prio && a.id < b.id); }

    void place(size_t i, const Entry& e) {
        heap_[i] = e;
        pos_[e.id] = int(i);
    }
    void up(size_t i) {
        const Entry e = heap_[i];
        while (i > 0) {
            const size_t parent = (i - 1) / 2;
            if (!less(e, heap_[parent])) break;
            place(i, heap_[parent]);
            i = parent;
        }
        place(i, e);
    }
    void down(size_t i) {
        const Entry e = heap_[i];
        const size_t n = heap_.size();
        while (true) {
            size_t c = 2 * i + 1;
            if (c >= n) break;
            if (c + 1 < n && less(heap_[c + 1], heap_[c])) ++c;
            if (!less(heap_[c], e)) break;
            place(i, heap_[c]);
            i = c;
        }
        place(i, e);
    }

    std::vector<Entry> heap_;
    std::vector<int> pos_;
};

}  // namespace of::decimation
