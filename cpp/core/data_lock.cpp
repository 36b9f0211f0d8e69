#include "openflipper/core/data_lock.h"

#include <map>
#include <mutex>

namespace of {

namespace {

struct Table {
    std::mutex mutex;
    std::map<const DataObject*, std::shared_ptr<std::shared_mutex>> locks;
};

Table& table() {
    static auto* t = new Table;  // leaked: jobs' threads may use it after static destructors ran
    return *t;
}

}  // namespace

std::shared_ptr<std::shared_mutex> data_lock(const DataObject& obj) {
    Table& t = table();
    std::lock_guard lock(t.mutex);
    auto& l = t.locks[&obj];
    if (!l) l = std::make_shared<std::shared_mutex>();
    return l;
}

void forget_data_lock(const DataObject& obj) {
    Table& t = table();
    std::lock_guard lock(t.mutex);
    t.locks.erase(&obj);
}

}  // namespace of
