#include "openflipper/types/thread_limit.h"

#include <tbb/global_control.h>

#include <memory>
#include <mutex>
#include <string>

#include "openflipper/core/errors.h"

namespace of {

namespace {
std::mutex limit_mutex;
std::unique_ptr<tbb::global_control> limit;  // the cap lives as long as this object
}  // namespace

void set_thread_limit(int n) {
    if (n < 0) throw InvalidInput("thread limit must be >= 1 (or 0 for no limit), got " + std::to_string(n));
    std::lock_guard lock(limit_mutex);
    limit.reset();
    if (n > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(n));
}

int thread_limit() { return int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)); }

}  // namespace of
